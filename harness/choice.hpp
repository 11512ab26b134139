// Resolving what a user asked for (variant, tuning, threads) into runnable solver choices.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "variants/registry.hpp"

namespace mps {

// Bad input from the command line (exit code 2); the message says what and where.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SolverChoice {
  const VariantEntry* variant;
  Tuning tuning;
  int threads;
  std::string isa;  // a dispatched variant's target when one was asked for ("" the best)
  std::string variant_name() const;  // the variant's name, name@TARGET when a target was asked for
  std::string label() const;         // variant_name/tuning/threads:N
  SolverOptions options() const { return {threads, tuning, 0, isa}; }
  // The instruction set it runs: a dispatched variant's target, else the variant's own.
  std::string target() const;
};

// Throws BadInput for an unknown variant, a tuning the variant does not take, threads < 1,
// or a variant this machine cannot run (with the reason).
// isa: the target of a dispatched variant ("" for MPS_ISA or the best); ignored by the others.
SolverChoice resolve_choice(const std::string& variant, const std::string& tuning, int threads,
                            const std::string& isa = "");

// The targets to run a variant on: "" (its default) for a variant of one instruction set; for
// a dispatched one the targets asked for, else every target this CPU runs when `every` (mps
// check, the tests), else "" (MPS_ISA or the best).
std::vector<std::string> targets_to_run(const VariantEntry& v,
                                        const std::vector<std::string>& asked, bool every);

// The tunings a variant takes: "none" for serial ones, the table for OpenMP ones.
std::vector<Tuning> tunings_of(const VariantEntry& v);

int physical_cores();  // of this machine, as OpenMP places "cores" sees them

}  // namespace mps
