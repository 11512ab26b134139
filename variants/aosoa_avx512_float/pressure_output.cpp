// aosoa_avx512_float pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/aosoa_avx512_float/kernels.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void pressure_output_impl(AosoaFloatState<M>& s) {
  pressure(s);
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(pressure_output)

}  // namespace mps::aosoa_avx512_float
