// nlist_hwy state: nlist_avx512's sorted structure of arrays and padded lists (NlistState),
// with the Highway target the solver runs on (chosen when it is made) and the walls' lists.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "variants/nlist_avx512/state.hpp"

namespace mps {

struct NlistHwyState : NlistState {
  std::int64_t target;   // Highway's bit for the target (HWY_AVX2, ...)
  std::size_t dispatch;  // its index in every kernel's HWY_EXPORT table
  NlistHwyState(const Params& p, const SolverOptions& o);
};

}  // namespace mps
