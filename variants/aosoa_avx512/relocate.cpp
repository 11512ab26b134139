// aosoa_avx512 relocation (the paper's Figure 3): each non-ghost particle, in id order, takes
// the next slot of its bucket: index, x8 y8 z8 position and velocity blocks, pressure.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"

namespace mps::aosoa_avx512 {

void relocate(AosoaState& s) { relocate_into_blocks(s); }

}  // namespace mps::aosoa_avx512
