// soa_avx512 pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/soa_avx512/kernels.hpp"

namespace mps::soa_avx512 {

void pressure_output(SoaState& s) { pressure(s); }

}  // namespace mps::soa_avx512
