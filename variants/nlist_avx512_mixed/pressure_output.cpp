// nlist_avx512_mixed pressure for output: the textbook's second MkPrs, the same code as
// pressure (which refreshes the float pairs update2 left stale).
#include "variants/nlist_avx512_mixed/kernels.hpp"

namespace mps::nlist_avx512_mixed {

void pressure_output(NlistMixedState& s) { pressure(s); }

}  // namespace mps::nlist_avx512_mixed
