// nlist_avx512 pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/nlist_avx512/kernels.hpp"

namespace mps::nlist_avx512 {

void pressure_output(NlistState& s) { pressure(s); }

}  // namespace mps::nlist_avx512
