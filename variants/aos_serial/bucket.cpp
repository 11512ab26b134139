// aos_serial bucket build (textbook MkBkt): append each non-ghost particle to its bucket's list.
#include "variants/aos_serial/kernels.hpp"

#include <algorithm>

namespace mps::aos_serial {

void bucket(AosState& s) {
  std::fill(s.bucket_first.begin(), s.bucket_first.end(), -1);
  std::fill(s.bucket_last.begin(), s.bucket_last.end(), -1);
  std::fill(s.next.begin(), s.next.end(), -1);
  const int n = static_cast<int>(s.p.size());
  const double* pos = s.p.pos.data();
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) continue;
    const int ib = bucket_of(s.params, pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    const int last = s.bucket_last[ib];
    s.bucket_last[ib] = i;
    if (last == -1)
      s.bucket_first[ib] = i;
    else
      s.next[last] = i;
  }
}

}  // namespace mps::aos_serial
