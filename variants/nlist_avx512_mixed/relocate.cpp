// nlist_avx512_mixed list build: nlist_avx512's (16 float lanes, padded lists of 8); the lists
// are the same, only the walks over them change.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"

namespace mps::nlist_avx512_mixed {

void relocate(NlistMixedState& s) { nlist_avx512::relocate(s); }

}  // namespace mps::nlist_avx512_mixed
