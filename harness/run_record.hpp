// The run record: the one JSON object a simulation leaves, written alike by `mps run --json`,
// `mps bench` and `mps sweep` (analysis/schemas/run_record.schema.json describes it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "harness/choice.hpp"
#include "harness/simulation.hpp"

namespace mps {

struct RunRecordInput {
  std::string scene;
  std::size_t particles = 0;
  const SolverChoice* choice = nullptr;
  long steps = 0;
  std::string status;  // ok, unstable, interrupted, error
  // The timed steps (wall time, kernel times and calls) and the run whose end state the record
  // names (ghosts, checksum, instability): the same run, except when a warm-up step timed apart
  // went unstable before any step was timed. Null: nothing ran (status error).
  const RunResult* timed = nullptr;
  const RunResult* final_state = nullptr;
  long unstable_step = 0;  // of the whole run, when status is unstable
  std::vector<std::pair<std::string, double>> counters;
};

// The identity of the run (scene, variant, target, precision, tuning, threads, steps, status)
// and, when it ran, its times, rates, ghosts, checksum (hexadecimal), counters and, for an
// unstable run, unstable_step, message and unstable_state.
nlohmann::json run_record(const RunRecordInput& input);

std::string hex_checksum(std::uint64_t value);

}  // namespace mps
