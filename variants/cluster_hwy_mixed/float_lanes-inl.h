// cluster_hwy_mixed float lanes, compiled once per Highway target (included after
// foreach_target.h): cluster_hwy's walk with the pair arithmetic on float lanes, two pieces of
// j-clusters of 4 in 8 floats on AVX2 and AVX-512 (a vector as wide as cluster_hwy's double
// one), one piece a vector elsewhere; each term widened to double before it is added to i's and
// j's sums, which stay cluster_hwy's: the same lanes, the same order, the same bits everywhere.
// (Include guard toggled per target, as Highway's own -inl headers do.)
#if defined(MPS_CLUSTER_HWY_MIXED_FLOAT_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef MPS_CLUSTER_HWY_MIXED_FLOAT_LANES_INL_H_
#undef MPS_CLUSTER_HWY_MIXED_FLOAT_LANES_INL_H_
#else
#define MPS_CLUSTER_HWY_MIXED_FLOAT_LANES_INL_H_
#endif

#include "variants/cluster_hwy/density-inl.h"
#include "variants/cluster_hwy/lanes-inl.h"
#include "variants/cluster_hwy_mixed/kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy_mixed::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
namespace fp64 = cluster_hwy::HWY_NAMESPACE;
using fp64::D4;
using fp64::IRow;
using fp64::JPiece;
using fp64::M4;
using fp64::RowSums;
using fp64::V4;
using DH = hn::Rebind<float, D4>;  // a piece's lanes as floats
// Where a j-cluster is one double vector (AVX2, AVX-512 at 256 bits), two j-clusters to a float
// vector of the same bytes; elsewhere one piece a vector.
#undef MPS_CLUSTER_TWO_A_VECTOR
#if HWY_TARGET == HWY_AVX2 || MPS_HWY_AVX512
#define MPS_CLUSTER_TWO_A_VECTOR 1
static_assert(fp64::kOnePiece, "a j-cluster is one double vector here");
using DF = hn::Repartition<float, D4>;
#else
#define MPS_CLUSTER_TWO_A_VECTOR 0
using DF = DH;
#endif
using VF = hn::Vec<DF>;
using MF = hn::Mask<DF>;

// The pieces of one float vector: a in the lower lanes, b (two a vector, lb) in the upper;
// la, lb: the lanes each meets (as bits; lb = 0: the upper half unused), ma, mb the same as
// masks. (References to the walk's own masks: SVE masks are sizeless and cannot be members.)
struct Pieces {
  const JPiece &a, &b;
  unsigned la, lb;
  const M4 &ma, &mb;
};

// The pieces' values of f[] (the float arrays reach a vector past the last particle).
HWY_INLINE VF load_pieces(const Pieces& j, const float* f) {
  const DH dh;
#if MPS_CLUSTER_TWO_A_VECTOR
  return hn::Combine(DF(), hn::LoadU(dh, f + j.b.k), hn::LoadU(dh, f + j.a.k));
#else
  return hn::LoadU(dh, f + j.a.k);
#endif
}

// weight_from_inverse on the lanes of m, 0 elsewhere.
HWY_INLINE VF weight_in(MF m, VF inv, VF re) {
  return hn::IfThenElseZero(m, nlist_hwy::HWY_NAMESPACE::weight_from_inverse(inv, re));
}

// to(piece, lanes, term) for each piece of v: its lanes widened to double. Terms past a pair's
// cut-off are 0 (the walks zero them), so the lanes are all those the row meets.
template <class To>
HWY_INLINE void widen(const Pieces& j, VF v, To&& to) {
  const D4 d;
#if MPS_CLUSTER_TWO_A_VECTOR
  const DH dh;
  to(j.a, j.ma, hn::PromoteTo(d, hn::LowerHalf(dh, v)));
  if (j.lb) to(j.b, j.mb, hn::PromoteTo(d, hn::UpperHalf(dh, v)));
#else
  to(j.a, j.ma, hn::PromoteTo(d, v));
#endif
}

// t to i's sum q (the pieces' lanes of it).
template <int K>
HWY_INLINE void add_to_i(const Pieces& j, VF t, RowSums<K>& sums, int q) {
  widen(j, t, [&](const JPiece& p, M4 m, V4 v) MPS_INLINE_LAMBDA { sums.add(q, p.l0, m, v); });
}

// t to the j particles' a[].
HWY_INLINE void add_to_j(const Pieces& j, VF t, double* a) {
  widen(j, t,
        [&](const JPiece& p, M4 m, V4 v) MPS_INLINE_LAMBDA { fp64::add_to_piece(p, m, v, a); });
}

// t to i's sum q and, unless j are walls, -t (antisymmetric) or t to the j particles' a[].
template <int K, bool kAntisymmetric = true>
HWY_INLINE void add_to_both(const Pieces& j, VF t, RowSums<K>& sums, int q, double* a, bool wall) {
  widen(j, t, [&](const JPiece& p, M4 m, V4 v) MPS_INLINE_LAMBDA {
    sums.add(q, p.l0, m, v);
    if (!wall) fp64::add_to_piece(p, m, kAntisymmetric ? hn::Neg(v) : v, a);
  });
}

// One call's number-density terms: w on the lanes of live within re, to i's sum q and to the j
// particles' densities (walls' too: walls have no lists of their own).
template <int K>
HWY_INLINE void add_density(const Pieces& j, MF live, VF dist2, VF inv, VF re, VF re2,
                            RowSums<K>& sums, int q, double* density) {
  const VF w = weight_in(hn::And(live, hn::Lt(dist2, re2)), inv, re);
  add_to_both<K, false>(j, w, sums, q, density, false);
}

// pair(pieces, live, dx, dy, dz, dist2, 1/r, wall) for i particle i against its j-clusters in
// list order, as cluster_hwy's for_each_pair, two pieces a call where they fit: d = x_j - x_i in
// float, dist2 floored, 1/r from the correctly rounded float square root and division (the same
// bits on every target); live: the pieces' lanes the row meets. kInverse false: no 1/r (0
// passed), for walks that need only the distance.
template <bool kInverse = true, class Pair>
HWY_INLINE void for_each_float_pair(const ClusterHwyMixedState& s, const IRow& i,
                                    const int* fluid_js, int fluid_count, const int* wall_js,
                                    int wall_count, Pair&& pair) {
  const DF d;
  const int half = static_cast<int>(hn::Lanes(DH()));
  const VF floor2 = hn::Set(d, static_cast<float>(s.params.min_dist2)), one = hn::Set(d, 1.0f);
  const VF xi = hn::Set(d, s.fx[i.k]), yi = hn::Set(d, s.fy[i.k]), zi = hn::Set(d, s.fz[i.k]);
  const auto evaluate = [&](const JPiece& a, unsigned la, const JPiece& b, unsigned lb,
                            bool wall) MPS_INLINE_LAMBDA {
    const M4 ma = fp64::mask_of<D4>(la), mb = fp64::mask_of<D4>(lb);
    const Pieces j{a, b, la, lb, ma, mb};
    const VF dx = hn::Sub(load_pieces(j, s.fx.data()), xi),
             dy = hn::Sub(load_pieces(j, s.fy.data()), yi),
             dz = hn::Sub(load_pieces(j, s.fz.data()), zi);
    const VF dist2 = fp64::separation2(dx, dy, dz, floor2);
    const MF live = fp64::mask_of<DF>(la | (lb << half));
    pair(j, live, dx, dy, dz, dist2, kInverse ? hn::Div(one, hn::Sqrt(dist2)) : hn::Zero(d), wall);
  };
#if MPS_CLUSTER_TWO_A_VECTOR
  // Two entries a step; each j-cluster one piece (for_each_piece's, at 4 lanes a vector).
  const int size = static_cast<int>(s.size());
  const auto piece = [&](int c) MPS_INLINE_LAMBDA {
    const int k = s.cluster_first[c], have = size - k;
    const unsigned lanes = ((1u << s.cluster_count[c]) - 1) & s.j_lanes;
    return JPiece{k, have, 0, lanes, lanes == 0xFu && have >= fp64::kM};
  };
  const auto walk = [&](const int* js, int count, bool wall) MPS_INLINE_LAMBDA {
    int e = 0;
    for (; e + 1 < count; e += 2) {
      const JPiece a = piece(js[e]), b = piece(js[e + 1]);
      evaluate(a, fp64::row_lanes(a, i.r, js[e] == i.c), b,
               fp64::row_lanes(b, i.r, js[e + 1] == i.c), wall);
    }
    if (e < count) {
      const JPiece a = piece(js[e]);
      evaluate(a, fp64::row_lanes(a, i.r, js[e] == i.c), a, 0, wall);
    }
  };
#else
  const auto walk = [&](const int* js, int count, bool wall) MPS_INLINE_LAMBDA {
    for (int e = 0; e < count; ++e) {
      const int jc = js[e];
      const bool self = jc == i.c;
      fp64::for_each_piece(s, jc, [&](const JPiece& j) MPS_INLINE_LAMBDA {
        const unsigned lanes = fp64::row_lanes(j, i.r, self);
        if (lanes) evaluate(j, lanes, j, 0, wall);
      });
    }
  };
#endif
  walk(fluid_js, fluid_count, false);
  walk(wall_js, wall_count, true);
}

}  // namespace
}  // namespace mps::cluster_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // MPS_CLUSTER_HWY_MIXED_FLOAT_LANES_INL_H_
