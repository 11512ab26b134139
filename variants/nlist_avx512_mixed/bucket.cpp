// nlist_avx512_mixed bucket build: nlist_avx512's parallel counting sort (walls first, once),
// then the float pairs the neighbour walks gather, rewritten from the sorted double state
// (the walls' once).
#include "kernels/phase.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"

namespace mps::nlist_avx512_mixed {

namespace {

void pack_range(NlistMixedState& s, int lo, int hi) {
  const double* o = s.params.domain_min.data();
  float *xy = s.xy.data(), *zw = s.zw.data(), *uv = s.uv.data();
#pragma omp parallel for schedule(static)
  for (int k = lo; k < hi; ++k) {
    xy[2 * k] = static_cast<float>(s.x[k] - o[0]),
           xy[2 * k + 1] = static_cast<float>(s.y[k] - o[1]);
    zw[2 * k] = static_cast<float>(s.z[k] - o[2]), zw[2 * k + 1] = static_cast<float>(s.w[k]);
    uv[2 * k] = static_cast<float>(s.u[k]), uv[2 * k + 1] = static_cast<float>(s.v[k]);
  }
}

}  // namespace

void pack(NlistMixedState& s) {
  const Phase phase(Kernel::list_build);                 // the lists' float pairs
  const std::size_t floats = 16 * ((s.size() + 7) / 8);  // whole groups: the walks load 8 pairs
  if (s.xy.size() != floats)
    for (auto* a : {&s.xy, &s.zw, &s.uv, &s.zp}) a->assign(floats, 0.0f);
  if (s.pairs == FloatPairs::walls_unwritten) pack_range(s, 0, s.walls());
  pack_range(s, s.walls(), s.live);  // ghosts are in no list
  // Before the first sort the walls are not yet in place.
  s.pairs = s.phase.walls_sorted() ? FloatPairs::current : FloatPairs::walls_unwritten;
  s.zp_stale = true;
}

void ensure_pairs(NlistMixedState& s, bool velocities) {
  if (pairs_to_write(s.pairs, velocities)) pack(s);
}

void bucket(NlistMixedState& s) {
  nlist_avx512::bucket(s);
  pack(s);
}

}  // namespace mps::nlist_avx512_mixed
