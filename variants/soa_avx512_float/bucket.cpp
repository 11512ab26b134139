// soa_avx512_float bucket build: a counting sort into the cell list (ids ascending within a
// bucket), as soa_avx512.
#include "variants/common/cell_list.hpp"
#include "variants/soa_avx512_float/kernels.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void bucket_impl(SoaFloatState<M>& s) {
  build_cell_list(s);
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(bucket)

}  // namespace mps::soa_avx512_float
