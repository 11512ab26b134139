// aosoa_avx512 pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/aosoa_avx512/kernels.hpp"

namespace mps::aosoa_avx512 {

void pressure_output(AosoaState& s) { pressure(s); }

}  // namespace mps::aosoa_avx512
