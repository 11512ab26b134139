// The registry notes the list variants (the nlist_avx512 and nlist_hwy families) share: where
// each of their kernels' work of a step is timed, since update1 sorts and lists.
#pragma once

#include <array>

#include "variants/common/table_solver.hpp"

namespace mps {

inline constexpr std::array<KernelNote, 2> kListPhaseNotes{{
    {Kernel::bucket, "in sort: only at the first step (a run sorts in update1)"},
    {Kernel::update1,
     "in sort: the move is made in the sort's first pass; the lists then built where the fluid "
     "is"},
}};

// The fp64 list variants' walks, with their own lists.
inline constexpr std::array<KernelNote, 5> kOwnListNotes{{
    kListPhaseNotes[0],
    kListPhaseNotes[1],
    {Kernel::relocate,
     "in list_build: the first step's build, then the check of update2's moves against the skin"},
    {Kernel::collision,
     "one lane per particle over the padded lists; also sums the number densities for pressure"},
    {Kernel::pressure,
     "in collision: the number densities come from collision's walk; here the equation of state"},
}};

// The mixed list variants: their fp64 sibling's lists, and float pairs written per list slot.
inline constexpr std::array<KernelNote, 2> kFloatPairListNotes{{
    kListPhaseNotes[0],
    {Kernel::update1,
     "in sort: the move is made in the sort's first pass; the lists and float pairs then built"},
}};

}  // namespace mps
