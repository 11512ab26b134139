// nlist_hwy_mixed pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/nlist_hwy_mixed/kernels.hpp"

namespace mps::nlist_hwy_mixed {

void pressure_output(NlistHwyMixedState& s) { pressure(s); }

}  // namespace mps::nlist_hwy_mixed
