// soa_avx512_float pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/soa_avx512_float/kernels.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void pressure_output_impl(SoaFloatState<M>& s) {
  pressure(s);
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(pressure_output)

}  // namespace mps::soa_avx512_float
