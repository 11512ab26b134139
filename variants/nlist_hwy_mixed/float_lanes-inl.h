// nlist_hwy_mixed float lanes, compiled once per Highway target (included after
// foreach_target.h): nlist_hwy's padded lists walked two slots a step on float vectors as wide
// as its double vectors (2N floats: slot t in the lower N lanes, slot t + 1 in the upper, the
// same N particles in both halves; one slot a step on SCALAR), each value read from a float
// pair ((x, y), (z, w), (u, v), (z, P)): on AVX2 and AVX-512 one 64-bit element brings both
// values of a neighbour (nlist_hwy's gather_at: N loads, or one masked gather). The two halves are
// folded and widened to double at the end; the arithmetic follows variants/common/avx512_float.hpp
// (nlist_avx512_mixed) lane by lane. (Include guard toggled per target, as Highway's own -inl
// headers do.)
#if defined(MPS_NLIST_HWY_MIXED_FLOAT_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef MPS_NLIST_HWY_MIXED_FLOAT_LANES_INL_H_
#undef MPS_NLIST_HWY_MIXED_FLOAT_LANES_INL_H_
#else
#define MPS_NLIST_HWY_MIXED_FLOAT_LANES_INL_H_
#endif

#include "variants/nlist_hwy/lanes-inl.h"
#include "variants/nlist_hwy/wall_sums-inl.h"
#include "variants/nlist_hwy_mixed/kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy_mixed::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
namespace fp64 = nlist_hwy::HWY_NAMESPACE;
using fp64::D;
using fp64::M;
using fp64::V;
using DH = hn::Rebind<float, D>;      // N floats: one per double lane
using DI32 = hn::Rebind<int32_t, D>;  // one slot's N list entries
#if HWY_TARGET == HWY_SCALAR
constexpr int kSlotsPerStep = 1;
using DF = DH;
#else
constexpr int kSlotsPerStep = 2;
using DF = hn::Repartition<float, D>;  // 2N floats: the bytes of a double vector
#endif
using DFI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using MF = hn::Mask<DF>;

// The lanes of `bits` (lane l: bit l, up to 16 lanes) as a float mask.
HWY_INLINE MF float_mask_of(unsigned bits) {
  const uint8_t bytes[8] = {
      static_cast<uint8_t>(bits), static_cast<uint8_t>(bits >> 8), 0, 0, 0, 0, 0, 0};
  return hn::LoadMaskBits(DF(), bytes);
}

// nlist_hwy's lane arithmetic, on float lanes.
using fp64::add_collision_pair;
using fp64::add_where;
using fp64::separation2;

// 1 / r in float. On AVX-512 as nlist_avx512_mixed: the 14-bit estimate (vrsqrt14ps) and one
// Newton step, within 4 ulp (the estimates below AVX-512 have 8 to 12 bits: one step is not
// enough). Elsewhere the correctly rounded square root and division: the same bits on every
// target below AVX-512.
HWY_INLINE VF inverse_distance(VF dist2) {
  const DF d;
#if MPS_HWY_AVX512
  const VF half = hn::Mul(dist2, hn::Set(d, 0.5f));
  const VF y{_mm512_rsqrt14_ps(dist2.raw)};
  return hn::Mul(y, hn::NegMulAdd(hn::Mul(half, y), y, hn::Set(d, 1.5f)));
#else
  return hn::Div(hn::Set(d, 1.0f), hn::Sqrt(dist2));
#endif
}

// weight_from_inverse: re (1/r) - 1 on the lanes of m, 0 elsewhere.
HWY_INLINE VF weight_from_inverse(MF m, VF inv, VF re) {
  return hn::IfThenElseZero(m, hn::Sub(hn::Mul(re, inv), hn::Set(DF(), 1.0f)));
}

// Lane l plus lane l + N: both slots' sums for the N particles, widened to double.
HWY_INLINE V fold_to_double(VF v) {
#if HWY_TARGET == HWY_SCALAR
  return hn::PromoteTo(D(), v);
#else
  const DH dh;
  return hn::PromoteTo(D(), hn::Add(hn::LowerHalf(dh, v), hn::UpperHalf(dh, v)));
#endif
}

// The lowest of lane l and lane l + N (the lower half's when they are equal or one is NaN).
HWY_INLINE hn::Vec<DH> fold_min(VF v) {
#if HWY_TARGET == HWY_SCALAR
  return v;
#else
  const DH dh;
  const hn::Vec<DH> lo = hn::LowerHalf(dh, v), hi = hn::UpperHalf(dh, v);
  return hn::IfThenElse(hn::Lt(hi, lo), hi, lo);
#endif
}

// The N particles' own value per half, widened: the lower half's lanes.
HWY_INLINE V lower_to_double(VF v) {
#if HWY_TARGET == HWY_SCALAR
  return hn::PromoteTo(D(), v);
#else
  return hn::PromoteTo(D(), hn::LowerHalf(DH(), v));
#endif
}

// The first (second) floats of the own pairs of the N particles from k, in both halves. (Pairs
// of vectors are never a struct here: SVE vectors are sizeless.)
HWY_INLINE VF own_first(const float* pairs, int k) {
  const DF d;
#if HWY_TARGET == HWY_SCALAR
  return hn::Set(d, pairs[2 * k]);
#else
  const VF v = hn::LoadU(d, pairs + 2 * k);
  return hn::ConcatEven(d, v, v);
#endif
}
HWY_INLINE VF own_second(const float* pairs, int k) {
  const DF d;
#if HWY_TARGET == HWY_SCALAR
  return hn::Set(d, pairs[2 * k + 1]);
#else
  const VF v = hn::LoadU(d, pairs + 2 * k);
  return hn::ConcatOdd(d, v, v);
#endif
}

// Two slots of the padded lists for N particles (one on SCALAR): the entries (the upper slot's
// are the lower's again when t is the last), the lanes holding a neighbour, the separation in
// float and the second float of the z pair (w or P) of each live entry.
// References to the walk's own vectors (SVE vectors cannot be members); inlined, the same code
// as a struct of values.
struct Slots {
  const hn::Vec<DI32>&lo, &hi;
  const hn::Vec<DFI>& idx;  // lo then hi
  const MF& live;
  const VF &dx, &dy, &dz, &dist2, &second;
};

// The pairs of the entries in m. AVX2 and AVX-512: each pair one 64-bit element, fetched by
// nlist_hwy's gather_at (masked on AVX-512, loads on AVX2) with the lists' 32-bit indices, then
// the even and odd floats. Elsewhere two float gathers of every lane (the padding lanes load
// their own particle's pair).
HWY_INLINE void gather_pairs_at(hn::Vec<DI32> lo_idx, hn::Vec<DI32> hi_idx, hn::Vec<DFI> idx, MF m,
                                const float* pairs, VF& first, VF& second) {
  const DF d;
#if MPS_HWY_AVX512 || HWY_TARGET == HWY_AVX2
  const double* p = reinterpret_cast<const double*>(pairs);  // read by the load instructions only
  const fp64::DI di;
#if MPS_HWY_AVX512
  const unsigned bits = m.raw;
  const M lo_mask{static_cast<__mmask8>(bits)}, hi_mask{static_cast<__mmask8>(bits >> 8)};
#else
  const M lo_mask = hn::FirstN(D(), hn::Lanes(D())),
          hi_mask = lo_mask;  // the loads take every lane
  (void)m;
#endif
  (void)idx;
  const VF lo = hn::BitCast(d, fp64::gather_at(lo_idx, hn::PromoteTo(di, lo_idx), lo_mask, p));
  const VF hi = hn::BitCast(d, fp64::gather_at(hi_idx, hn::PromoteTo(di, hi_idx), hi_mask, p));
  first = hn::ConcatEven(d, hi, lo);
  second = hn::ConcatOdd(d, hi, lo);
#else
  (void)lo_idx, (void)hi_idx, (void)m;
  const hn::Vec<DFI> at = hn::Add(idx, idx);
  first = hn::GatherIndex(d, pairs, at);
  second = hn::GatherIndex(d, pairs + 1, at);
#endif
}
HWY_INLINE void gather_pairs(const Slots& b, MF m, const float* pairs, VF& first, VF& second) {
  gather_pairs_at(b.lo, b.hi, b.idx, m, pairs, first, second);
}

// Walks the padded lists of lanes l0 .. l0 + N - 1 of group g two slots at a time: the lanes in
// `lanes` whose slot holds a neighbour are live; positions from xy and z_pairs (zw or zp).
template <class F>
HWY_INLINE void for_each_slot_pair(const NlistHwyMixedState& s, int g, int l0, unsigned lanes,
                                   const float* z_pairs, F&& f) {
  const DF d;
  const DFI di;
  const DI32 di32;
  [[maybe_unused]] const int n = static_cast<int>(hn::Lanes(D())), k = 8 * g + l0;
  const VF xi = own_first(s.xy.data(), k), yi = own_second(s.xy.data(), k);
  const VF zi = own_first(z_pairs, k);
#if HWY_TARGET == HWY_SCALAR
  const hn::Vec<DFI> self = hn::Set(di, k);
#else
  const hn::Vec<DFI> self = hn::Combine(di, hn::Iota(di32, k), hn::Iota(di32, k));
#endif
  const VF floor2 = hn::Set(d, static_cast<float>(s.params.min_dist2));
  const unsigned targets = lanes & (s.lane_mask >> l0);
  const int* slot = s.ell.data() + s.ell_offset[g] + l0;
  for (int t = 0, slots = s.ell_length[g]; t < slots;
       t += kSlotsPerStep, slot += 8 * kSlotsPerStep) {
    const hn::Vec<DI32> lo = hn::LoadU(di32, slot);
#if HWY_TARGET == HWY_SCALAR
    const hn::Vec<DI32> hi = lo;
    const hn::Vec<DFI> idx = lo;
    const unsigned have = targets;
#else
    const bool both = t + 1 < slots;
    const hn::Vec<DI32> hi = both ? hn::LoadU(di32, slot + 8) : lo;
    const hn::Vec<DFI> idx = hn::Combine(di, hi, lo);
    const unsigned have = both ? targets | targets << n : targets;
#endif
    const MF live = hn::And(float_mask_of(have), hn::RebindMask(d, hn::Ne(idx, self)));
    VF x, y, z, second;
    gather_pairs_at(lo, hi, idx, live, s.xy.data(), x, y);
    gather_pairs_at(lo, hi, idx, live, z_pairs, z, second);
    const VF dx = hn::Sub(x, xi), dy = hn::Sub(y, yi), dz = hn::Sub(z, zi);
    const VF dist2 = separation2(dx, dy, dz, floor2);
    f(Slots{lo, hi, idx, live, dx, dy, dz, dist2, second});
  }
}

// One step's number-density terms: into ni for the lanes' particles, and to their walls
// (nlist_hwy's fixed-point wall sums, each float weight widened exactly).
HWY_INLINE void add_number_density(fp64::WallSums& mine, const Slots& b, VF re, VF re2, VF& ni) {
  const DF d;
  const MF in_range = hn::And(b.live, hn::Lt(b.dist2, re2));
  const VF w = weight_from_inverse(in_range, inverse_distance(b.dist2), re);
  ni = add_where(in_range, ni, w);
  const MF to_walls =
      hn::And(in_range, hn::RebindMask(d, hn::Lt(b.idx, hn::Set(DFI(), mine.walls))));
  if (hn::AllFalse(d, to_walls)) return;
  HWY_ALIGN int32_t idx[16];
  HWY_ALIGN float weights[16];
  uint8_t bits[8] = {0};
  hn::Store(b.idx, DFI(), idx);
  hn::Store(w, d, weights);
  hn::StoreMaskBits(d, to_walls, bits);
  for (unsigned m = bits[0] | static_cast<unsigned>(bits[1]) << 8; m; m &= m - 1) {
    const int l = __builtin_ctz(m);
    mine.wall[mine.count] = idx[l];
    mine.scaled[mine.count++] = static_cast<double>(weights[l]) * fp64::kWallSumScale;
  }
  if (mine.count > fp64::WallSums::kCapacity - 16) mine.flush();
}

}  // namespace
}  // namespace mps::nlist_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // MPS_NLIST_HWY_MIXED_FLOAT_LANES_INL_H_
