// soa_avx512 relocation: none; the SoA layout gathers through the cell list.
#include "variants/soa_avx512/kernels.hpp"

namespace mps::soa_avx512 {

void relocate(SoaState&) {}

}  // namespace mps::soa_avx512
