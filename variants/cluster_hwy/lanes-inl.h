// cluster_hwy lane helpers, compiled once per Highway target (included after foreach_target.h):
// a j-cluster is 4 lanes, one vector on AVX2 and AVX-512 (256-bit), two on SSE4 and NEON, four
// scalars on SCALAR, each i particle broadcast against them (the GROMACS 4x4 scheme). Every lane
// sums the same terms in the same order on every target, so the results are the same bits on all
// of them; the walk visits the rows of buckets by colour (state.hpp), so they are the same bits
// for any thread count and schedule too.
// (Include guard toggled per target, as Highway's own -inl headers do.)
#if defined(MPS_CLUSTER_HWY_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef MPS_CLUSTER_HWY_LANES_INL_H_
#undef MPS_CLUSTER_HWY_LANES_INL_H_
#else
#define MPS_CLUSTER_HWY_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include "variants/cluster_hwy/kernels.hpp"
#include "variants/nlist_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using D4 = hn::CappedTag<double, 4>;
using V4 = hn::Vec<D4>;
using M4 = hn::Mask<D4>;
using nlist_hwy::HWY_NAMESPACE::add_where;
using nlist_hwy::HWY_NAMESPACE::load_lanes;
using nlist_hwy::HWY_NAMESPACE::mask_of;
using nlist_hwy::HWY_NAMESPACE::separation2;
using nlist_hwy::HWY_NAMESPACE::store_lanes;

constexpr int kM = ClusterHwyState::kClusterSize;

// 1 / r of four rows' r^2 without the divider (a square root and a division take 12 cycles a
// vector on AVX2, most of a pair's cost): the classic bit-shift guess of 1 / sqrt(r^2) (within
// 3.5 %) refined by four Newton steps y <- y (3/2 - (r^2 / 2) y y), each squaring the error:
// within a few ulp. The four rows' steps interleaved, as their chains are independent. Integer
// and IEEE operations only, no FMA: the same bits on every target. (Lanes out of range, r^2
// infinite, come out NaN and are masked by the callers.)
HWY_INLINE void inverse_distances(V4 a2, V4 b2, V4 c2, V4 d2, V4& a, V4& b, V4& c, V4& d) {
  const D4 t;
  const hn::RebindToSigned<D4> ti;
  const auto guess = [&](V4 x2) HWY_ATTR {
    return hn::BitCast(
        t, hn::Sub(hn::Set(ti, 0x5FE6EB50C7B537A9LL), hn::ShiftRight<1>(hn::BitCast(ti, x2))));
  };
  const V4 half = hn::Set(t, 0.5), three_halves = hn::Set(t, 1.5);
  const V4 ha = hn::Mul(a2, half), hb = hn::Mul(b2, half), hc = hn::Mul(c2, half),
           hd = hn::Mul(d2, half);
  a = guess(a2), b = guess(b2), c = guess(c2), d = guess(d2);
  for (int step = 0; step < 4; ++step) {
    a = hn::Mul(a, hn::Sub(three_halves, hn::Mul(hn::Mul(ha, a), a)));
    b = hn::Mul(b, hn::Sub(three_halves, hn::Mul(hn::Mul(hb, b), b)));
    c = hn::Mul(c, hn::Sub(three_halves, hn::Mul(hn::Mul(hc, c), c)));
    d = hn::Mul(d, hn::Sub(three_halves, hn::Mul(hn::Mul(hd, d), d)));
  }
}

// The i-cluster: its first sorted index, its fluid lanes as bits, its coordinates (rows past the
// cluster far away).
struct ICluster {
  int first, count;
  unsigned rows;
  double x[kM], y[kM], z[kM];
};

HWY_INLINE ICluster i_cluster(const ClusterHwyState& s, int c) {
  ICluster ic;
  ic.first = s.cluster_first[c], ic.count = s.cluster_count[c], ic.rows = 0;
  for (int r = 0; r < kM; ++r) {
    const bool here = r < ic.count;
    const int k = ic.first + (here ? r : 0);
    ic.x[r] = here ? s.x[k] : NlistState::kFarAway;
    ic.y[r] = here ? s.y[k] : NlistState::kFarAway;
    ic.z[r] = here ? s.z[k] : NlistState::kFarAway;
    ic.rows |= static_cast<unsigned>(here && s.type[k] == kFluid) << r;
  }
  return ic;
}

// One piece of a j-cluster: lanes l0 .. l0 + N - 1, those of the cluster (`lanes`, as bits from
// l0), their first sorted index and how many exist before the arrays end, their coordinates.
struct JPiece {
  int k, have, l0;
  unsigned lanes;
  bool whole;  // every lane of the vector is the cluster's: stores need no mask
};

// f(piece, xj, yj, zj) for each piece of j-cluster c.
template <class F>
HWY_INLINE void for_each_piece(const ClusterHwyState& s, int c, F&& f) {
  const D4 d;
  const int n = static_cast<int>(hn::Lanes(d)), size = static_cast<int>(s.size());
  const int first = s.cluster_first[c];
  const unsigned bits = ((1u << s.cluster_count[c]) - 1) & s.j_lanes, all = (1u << n) - 1;
  for (int l0 = 0; l0 < kM; l0 += n) {
    const unsigned lanes = (bits >> l0) & all;
    if (!lanes) continue;
    const int k = first + l0, have = size - k;
    const JPiece piece{k, have, l0, lanes, lanes == all && have >= n};
    f(piece, load_lanes<D4>(s.x.data() + k, have), load_lanes<D4>(s.y.data() + k, have),
      load_lanes<D4>(s.z.data() + k, have));
  }
}

// The lanes of piece j that row r of the i-cluster meets, as bits: all of the piece's, or for
// the cluster with itself those after r (each pair once).
HWY_INLINE unsigned row_lanes(const JPiece& j, int r, bool self) {
  const unsigned after = self ? (0xFu << (r + 1)) >> j.l0 : 0xFu;
  return j.lanes & after;
}

// The piece's values of a[] (its lanes; the others' not used).
HWY_INLINE V4 load_piece(const JPiece& j, const double* a) {
  return load_lanes<D4>(a + j.k, j.have);
}

// a[] += v on the piece's lanes, touching no other (they may be another row's, on another
// thread).
HWY_INLINE void add_to_piece(const JPiece& j, V4 v, double* a) {
  const D4 d;
  const V4 sum = hn::Add(load_lanes<D4>(a + j.k, j.have), v);
  if (j.whole)
    hn::StoreU(sum, d, a + j.k);
  else
    store_lanes(sum, mask_of<D4>(j.lanes), a + j.k, j.have);
}

// The i-cluster's sums of K quantities, one per row and j lane, kept in memory (SVE vectors
// cannot sit in arrays): each lane sums its terms in list order; a row's total adds its 4 lanes
// as (0 + 1) + (2 + 3), the same on every target.
template <int K>
struct ISums {
  HWY_ALIGN double lane[K][kM * kM] = {};
  // Adds t to quantity q of row r on the lanes of m (piece from lane l0).
  HWY_INLINE void add(int q, int r, int l0, M4 m, V4 t) {
    const D4 d;
    double* p = lane[q] + kM * r + l0;
    hn::Store(add_where(m, hn::Load(d, p), t), d, p);
  }
  double total(int q, int r) const {
    const double* p = lane[q] + kM * r;
    return (p[0] + p[1]) + (p[2] + p[3]);
  }
};

// The fluid's i-clusters, colour by colour (each colour's rows on any thread, in the tuning's
// schedule; a barrier between colours): f(c, fluid_js, fluid_count, wall_js, wall_count) for
// each i-cluster c of its half list. Opens its own parallel region.
template <class F>
HWY_INLINE void for_each_i_cluster(ClusterHwyState& s, F&& f) {
#pragma omp parallel
  for (int colour = 0; colour < ClusterHwyState::kColours; ++colour) {
#pragma omp for schedule(runtime)
    for (int q = s.colour_start[colour]; q < s.colour_start[colour + 1]; ++q) {
      const int r = s.colour_rows[q];
      const ClusterHwyState::RowList& list = s.row_lists[r];
      const int* const j = list.j.data();
      for (int i = 0, n = s.row_fluid[r + 1] - s.row_fluid[r]; i < n; ++i)
        f(s.row_fluid[r] + i, j + list.begin[i], list.walls[i] - list.begin[i], j + list.walls[i],
          list.begin[i + 1] - list.walls[i]);
    }
  }
}

// The pairs of i-cluster c (ic) with its j-clusters, fluid ones then walls (wall: true), a piece
// of a j-cluster at a time: begin(piece, wall) before its rows (to load what the kernel reads of
// it), pair(piece, row, lanes, dx, dy, dz, dist2, 1/r, wall) for each of the 4 rows of ic (d =
// x_j - x_i, dist2 floored; lanes: those it meets, none for a row past the cluster or not fluid),
// done(piece, wall) after them (where the j sums go to memory). The 4 rows' geometry comes
// first, straight-line and without branches, so their 1/r chains overlap.
template <class Begin, class Pair, class Done>
HWY_INLINE void for_each_pair_row(const ClusterHwyState& s, int c, const ICluster& ic,
                                  const int* fluid_js, int fluid_count, const int* wall_js,
                                  int wall_count, Begin&& begin, Pair&& pair, Done&& done) {
  const D4 d;
  const V4 floor2 = hn::Set(d, s.params.min_dist2);
  const V4 x0 = hn::Set(d, ic.x[0]), x1 = hn::Set(d, ic.x[1]), x2 = hn::Set(d, ic.x[2]),
           x3 = hn::Set(d, ic.x[3]), y0 = hn::Set(d, ic.y[0]), y1 = hn::Set(d, ic.y[1]),
           y2 = hn::Set(d, ic.y[2]), y3 = hn::Set(d, ic.y[3]), z0 = hn::Set(d, ic.z[0]),
           z1 = hn::Set(d, ic.z[1]), z2 = hn::Set(d, ic.z[2]), z3 = hn::Set(d, ic.z[3]);
  const auto walk = [&](const int* js, int count, bool wall) HWY_ATTR {
    for (int e = 0; e < count; ++e) {
      const int jc = js[e];
      const bool self = jc == c;
      for_each_piece(s, jc, [&](const JPiece& j, V4 xj, V4 yj, V4 zj) HWY_ATTR {
        begin(j, wall);
        const auto row_mask = [&](int r) HWY_ATTR {
          return mask_of<D4>(((ic.rows >> r) & 1) ? row_lanes(j, r, self) : 0u);
        };
        const V4 dx0 = hn::Sub(xj, x0), dy0 = hn::Sub(yj, y0), dz0 = hn::Sub(zj, z0);
        const V4 dx1 = hn::Sub(xj, x1), dy1 = hn::Sub(yj, y1), dz1 = hn::Sub(zj, z1);
        const V4 dx2 = hn::Sub(xj, x2), dy2 = hn::Sub(yj, y2), dz2 = hn::Sub(zj, z2);
        const V4 dx3 = hn::Sub(xj, x3), dy3 = hn::Sub(yj, y3), dz3 = hn::Sub(zj, z3);
        const V4 r0 = separation2(dx0, dy0, dz0, floor2), r1 = separation2(dx1, dy1, dz1, floor2),
                 r2 = separation2(dx2, dy2, dz2, floor2), r3 = separation2(dx3, dy3, dz3, floor2);
        V4 i0 = r0, i1 = r1, i2 = r2, i3 = r3;
        inverse_distances(r0, r1, r2, r3, i0, i1, i2, i3);
        pair(j, 0, row_mask(0), dx0, dy0, dz0, r0, i0, wall);
        pair(j, 1, row_mask(1), dx1, dy1, dz1, r1, i1, wall);
        pair(j, 2, row_mask(2), dx2, dy2, dz2, r2, i2, wall);
        pair(j, 3, row_mask(3), dx3, dy3, dz3, r3, i3, wall);
        done(j, wall);
      });
    }
  };
  walk(fluid_js, fluid_count, false);
  walk(wall_js, wall_count, true);
}

// Sets a[k] = 0 (or value(k)) for the fluid, in a parallel loop of its own.
template <class Value>
HWY_INLINE void for_fluid(ClusterHwyState& s, Value&& value) {
  const int first = s.walls(), live = s.live;
#pragma omp parallel for schedule(static)
  for (int k = first; k < live; ++k)
    if (s.type[k] == kFluid) value(k);
}

}  // namespace
}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // MPS_CLUSTER_HWY_LANES_INL_H_
