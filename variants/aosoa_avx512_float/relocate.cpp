// aosoa_avx512_float relocation (the paper's Figure 3 in 16 lanes): each non-ghost particle, in
// id order, takes the next slot of its bucket; positions rounded to float (mixed: relative to
// the bucket's corner), velocities and pressure rounded to float.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void relocate_impl(AosoaFloatState<M>& s) {
  relocate_into_blocks(s);
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(relocate)

}  // namespace mps::aosoa_avx512_float
