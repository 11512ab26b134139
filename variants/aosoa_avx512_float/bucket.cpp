// aosoa_avx512_float bucket build: each particle's bucket and every bucket's count; a bucket
// fuller than the capacity grows the blocks (counted, reported) instead of overrunning them.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void bucket_impl(AosoaFloatState<M>& s) {
  count_into_buckets(s);
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(bucket)

}  // namespace mps::aosoa_avx512_float
