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
  std::string label() const;  // variant/tuning/threads:N
  SolverOptions options() const { return {threads, tuning, 0}; }
};

// Throws BadInput for an unknown variant, a tuning the variant does not take, threads < 1,
// or a variant this machine cannot run (with the reason).
SolverChoice resolve_choice(const std::string& variant, const std::string& tuning, int threads);

// The tunings a variant takes: "none" for serial ones, the table for OpenMP ones.
std::vector<Tuning> tunings_of(const VariantEntry& v);

int physical_cores();  // of this machine, as OpenMP places "cores" sees them

}  // namespace mps
