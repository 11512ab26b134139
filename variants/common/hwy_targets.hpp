// The Highway targets this build holds and this CPU runs, and the choice of one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "variants/solver.hpp"

namespace mps {

struct HwyTarget {
  std::string name;  // Highway's: AVX3_DL, AVX3, AVX2, SSE4, SSSE3, EMU128, NEON, SVE, ...
  std::int64_t bit;
};

// Compiled and supported here, best first; MPS_FORCE_NO_AVX512=1 drops the AVX-512 ones.
std::vector<HwyTarget> runnable_hwy_targets();
// Every target compiled into the Highway variants, best first.
std::vector<HwyTarget> compiled_hwy_targets();
// isa ("" for the best) among the runnable ones, by Highway's name (resolve_choice has already
// matched what a user typed, and MPS_ISA); throws std::invalid_argument naming the runnable
// ones otherwise.
HwyTarget choose_hwy_target(const std::string& isa);
// Its index in an HWY_EXPORT table of this build.
std::size_t hwy_dispatch_index(std::int64_t bit);
// A Highway variant's availability (some target runs here) and its runnable targets' names,
// for VariantEntry::availability and VariantEntry::targets.
Availability hwy_availability();
std::vector<std::string> hwy_target_names();

}  // namespace mps
