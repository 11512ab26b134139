// nlist_hwy pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/nlist_hwy/kernels.hpp"

namespace mps::nlist_hwy {

void pressure_output(NlistHwyState& s) { pressure(s); }

}  // namespace mps::nlist_hwy
