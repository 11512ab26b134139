// soa_avx512_float relocation: none; the layout gathers through the cell list (the float
// mirrors are kept current by the kernels that change what they mirror).
#include "variants/soa_avx512_float/kernels.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void relocate_impl(SoaFloatState<M>&) {}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(relocate)

}  // namespace mps::soa_avx512_float
