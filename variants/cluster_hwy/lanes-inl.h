// cluster_hwy lane helpers, compiled once per Highway target (included after foreach_target.h):
// a j-cluster is 4 lanes, one vector on AVX2 and AVX-512 (256-bit), two on SSE4 and NEON, four
// scalars on SCALAR, each i particle of an i-cluster broadcast against the j-clusters its row of
// the list holds (the GROMACS 4x4 scheme, pruned per i row). Every lane sums the same terms in the
// same order on every target, so the results are the same bits on all of them; the walk visits
// the rows of buckets by colour (state.hpp), so they are the same bits for any thread count and
// schedule too.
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

// On the walks' lambdas: inlined, or gcc 12 calls the pair terms out of line for every
// j-cluster (forcing them inline took a 400-step viscosity from 2.8 to 1.8 s here).
#ifndef MPS_INLINE_LAMBDA
#define MPS_INLINE_LAMBDA HWY_ATTR __attribute__((always_inline))
#endif

// One piece of a j-cluster: lanes l0 .. l0 + N - 1, those of the cluster (`lanes`, as bits from
// l0), their first sorted index and how many exist before the arrays end, their coordinates.
struct JPiece {
  int k, have, l0;
  unsigned lanes;
  bool whole;  // every lane of the vector is the cluster's: stores need no mask
};

// f(piece) for each piece of j-cluster c.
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
    f(JPiece{k, have, l0, lanes, lanes == all && have >= n});
  }
}

// The lanes of piece j that row r of an i-cluster meets, as bits: all of the piece's, or for
// the cluster with itself those after r (each pair once).
HWY_INLINE unsigned row_lanes(const JPiece& j, int r, bool self) {
  const unsigned after = self ? (0xFu << (r + 1)) >> j.l0 : 0xFu;
  return j.lanes & after;
}

// The piece's values of a[] (its lanes; the others' not used).
HWY_INLINE V4 load_piece(const JPiece& j, const double* a) {
  return load_lanes<D4>(a + j.k, j.have);
}

// a[] += v on the lanes of m (within the piece's), touching no other lane: they may be another
// row's, on another thread.
HWY_INLINE void add_to_piece(const JPiece& j, M4 m, V4 v, double* a) {
  const D4 d;
  const V4 held = load_lanes<D4>(a + j.k, j.have), sum = add_where(m, held, v);
  if (j.whole)
    hn::StoreU(sum, d, a + j.k);
  else
    store_lanes(sum, mask_of<D4>(j.lanes), a + j.k, j.have);
}

// v on the lanes of m where it is below held, else held: as the scalar `if (P < Pmin) Pmin = P`,
// a NaN v is ignored.
HWY_INLINE V4 lower(M4 m, V4 v, V4 held) {
  return hn::IfThenElse(hn::And(m, hn::Lt(v, held)), v, held);
}

// An i particle's sums of K quantities, one per j lane: each lane sums its terms in list order;
// the total adds the 4 lanes as (0 + 1) + (2 + 3), the same on every target. Where a j-cluster
// is one vector (AVX2, AVX-512 at 256 bits) the sums are K vectors, kept in registers; elsewhere
// (two or four pieces, or SVE, whose sizeless vectors cannot sit in arrays) in memory.
#if HWY_HAVE_SCALABLE
constexpr bool kOnePiece = false;
#else
constexpr bool kOnePiece = hn::MaxLanes(D4()) == kM;
#endif

template <int K, bool kInRegisters = kOnePiece>
struct RowSums {
  HWY_ALIGN double lane[K][kM];
  RowSums() {
    const D4 d;
    const int n = static_cast<int>(hn::Lanes(d));
    for (int q = 0; q < K; ++q)
      for (int l0 = 0; l0 < kM; l0 += n) hn::Store(hn::Zero(d), d, lane[q] + l0);
  }
  // Sets quantity q to v on every lane.
  HWY_INLINE void start(int q, V4 v) {
    const D4 d;
    const int n = static_cast<int>(hn::Lanes(d));
    for (int l0 = 0; l0 < kM; l0 += n) hn::Store(v, d, lane[q] + l0);
  }
  // Adds t to quantity q on the lanes of m (piece from lane l0).
  HWY_INLINE void add(int q, int l0, M4 m, V4 t) {
    const D4 d;
    double* p = lane[q] + l0;
    hn::Store(add_where(m, hn::Load(d, p), t), d, p);
  }
  // Lowers quantity q to v on the lanes of m where v is below it (a NaN v is ignored).
  HWY_INLINE void lower(int q, int l0, M4 m, V4 v) {
    const D4 d;
    double* p = lane[q] + l0;
    hn::Store(HWY_NAMESPACE::lower(m, v, hn::Load(d, p)), d, p);
  }
  const double* lanes(int q) const { return lane[q]; }
  double total(int q) const { return (lane[q][0] + lane[q][1]) + (lane[q][2] + lane[q][3]); }
};

#if !HWY_HAVE_SCALABLE  // (SVE vectors cannot be array elements, even in a template unused)
template <int K>
struct RowSums<K, true> {
  V4 sum[K];
  HWY_ALIGN mutable double out[kM];
  RowSums() {
    for (int q = 0; q < K; ++q) sum[q] = hn::Zero(D4());
  }
  HWY_INLINE void start(int q, V4 v) { sum[q] = v; }
  HWY_INLINE void add(int q, int, M4 m, V4 t) { sum[q] = add_where(m, sum[q], t); }
  HWY_INLINE void lower(int q, int, M4 m, V4 v) { sum[q] = HWY_NAMESPACE::lower(m, v, sum[q]); }
  const double* lanes(int q) const {
    hn::Store(sum[q], D4(), out);
    return out;
  }
  double total(int q) const {
    const double* l = lanes(q);
    return (l[0] + l[1]) + (l[2] + l[3]);
  }
};
#endif

// An i particle of the list: its sorted index, its cluster and row in it.
struct IRow {
  int k, c, r;
};

// The fluid's i particles, colour by colour (each colour's rows of buckets on any thread, in the
// tuning's schedule; a barrier between colours): f(i, fluid_js, fluid_count, wall_js, wall_count)
// for each, with its row of the half list. Opens its own parallel region.
template <class F>
HWY_INLINE void for_each_i_row(ClusterHwyState& s, F&& f) {
#pragma omp parallel
  for (int colour = 0; colour < ClusterHwyState::kColours; ++colour) {
#pragma omp for schedule(runtime)
    for (int q = s.colour_start[colour]; q < s.colour_start[colour + 1]; ++q) {
      const int row = s.colour_rows[q];
      const ClusterHwyState::RowList& list = s.row_lists[row];
      const int* const j = list.j.data();
      for (int i = 0, n = s.row_fluid[row + 1] - s.row_fluid[row]; i < n; ++i) {
        const int c = s.row_fluid[row] + i, first = s.cluster_first[c];
        for (int r = 0; r < s.cluster_count[c]; ++r) {
          if (s.type[first + r] != kFluid) continue;
          const int e = kM * i + r;
          f(IRow{first + r, c, r}, j + list.begin[e], list.walls[e] - list.begin[e],
            j + list.walls[e], list.begin[e + 1] - list.walls[e]);
        }
      }
    }
  }
}

// pair(piece, lanes, dx, dy, dz, dist2, 1/r, wall) for i particle i against each piece of its
// j-clusters, in list order, fluid ones then walls (wall: true); d = x_j - x_i, dist2 floored,
// 1/r from a correctly rounded square root and division (no fused multiply-adds: the same bits
// on every target); lanes: the piece's (for i's own cluster those after i: each pair once).
// kInverse false: no 1/r (0 passed), for walks that need only the distance.
template <bool kInverse = true, class Pair>
HWY_INLINE void for_each_pair(const ClusterHwyState& s, const IRow& i, const int* fluid_js,
                              int fluid_count, const int* wall_js, int wall_count, Pair&& pair) {
  const D4 d;
  const V4 floor2 = hn::Set(d, s.params.min_dist2), one = hn::Set(d, 1.0);
  const V4 xi = hn::Set(d, s.x[i.k]), yi = hn::Set(d, s.y[i.k]), zi = hn::Set(d, s.z[i.k]);
  const auto walk = [&](const int* js, int count, bool wall) MPS_INLINE_LAMBDA {
    for (int e = 0; e < count; ++e) {
      const int jc = js[e];
      const bool self = jc == i.c;
      for_each_piece(s, jc, [&](const JPiece& j) MPS_INLINE_LAMBDA {
        const unsigned lanes = row_lanes(j, i.r, self);
        if (!lanes) return;
        const V4 dx = hn::Sub(load_piece(j, s.x.data()), xi),
                 dy = hn::Sub(load_piece(j, s.y.data()), yi),
                 dz = hn::Sub(load_piece(j, s.z.data()), zi);
        const V4 dist2 = separation2(dx, dy, dz, floor2);
        pair(j, mask_of<D4>(lanes), dx, dy, dz, dist2,
             kInverse ? hn::Div(one, hn::Sqrt(dist2)) : hn::Zero(d), wall);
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
