// aosoa_avx512 bucket build: each particle's bucket and every bucket's count; a bucket fuller
// than the capacity grows the blocks (counted, reported) instead of overrunning them.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"

namespace mps::aosoa_avx512 {

void bucket(AosoaState& s) { count_into_buckets(s); }

}  // namespace mps::aosoa_avx512
