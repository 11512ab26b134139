// soa_avx512 bucket build: a counting sort into the cell list (ids ascending within a bucket).
#include "variants/common/cell_list.hpp"
#include "variants/soa_avx512/kernels.hpp"

namespace mps::soa_avx512 {

void bucket(SoaState& s) { build_cell_list(s); }

}  // namespace mps::soa_avx512
