// The run plan: what a command asked for (variants, tunings, threads, targets, repeats)
// expanded into the solver choices to run, shared by every command that iterates them.
#pragma once

#include <string>
#include <vector>

#include "harness/choice.hpp"

namespace mps {

struct PlanRequest {
  std::vector<std::string> variants;     // empty: every variant this machine runs
  std::vector<std::string> tunings;      // empty: see every_tuning_by_default; "all": every
                                         // tuning; "default": each variant's default
  std::vector<int> threads;              // serial variants run at 1 thread whatever the list
  std::vector<std::string> isas;         // dispatched variants' targets (empty: see every_target)
  bool every_tuning_by_default = false;  // check: every tuning; bench: each variant's default
  bool every_target = false;             // check: every target this CPU runs; bench: the best
  int repeats = 1;
};

struct PlannedRun {
  SolverChoice choice;
  int repeat;
};

struct Plan {
  std::vector<SolverChoice> configurations;
  // Repeats x configurations, round-robin, so that a busy spell on a shared machine slows one
  // repeat of every configuration rather than all of one.
  std::vector<PlannedRun> runs;
  std::vector<std::pair<std::string, std::string>> unavailable;  // variant, why (not asked for)
  std::vector<std::string> not_implemented;  // variant/tuning asked for that a variant lacks
};

// BadInput for an unknown variant or tuning, or a variant asked for that this machine cannot
// run; an empty plan is the caller's to refuse.
Plan make_plan(const PlanRequest& request);

}  // namespace mps
