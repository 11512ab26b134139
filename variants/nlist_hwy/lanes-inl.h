// nlist_hwy lane helpers, compiled once per Highway target (included after foreach_target.h):
// a group of 8 particles is 8 / N vectors of N doubles (N = 1 on SCALAR, 2 on SSE4 and NEON, 4 on
// AVX2, 8 on AVX-512; capped at 8), so the padded lists are the same on every target and so is
// each lane's sum, term by term. Loads and stores at the end of the arrays go through a copy:
// no access ever reaches past a particle array.
// (Include guard toggled per target, as Highway's own -inl headers do.)
#if defined(MPS_NLIST_HWY_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef MPS_NLIST_HWY_LANES_INL_H_
#undef MPS_NLIST_HWY_LANES_INL_H_
#else
#define MPS_NLIST_HWY_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include "kernels/pair_interactions.hpp"
#include "kernels/parallel_region.hpp"
#include "variants/common/nlist_schedule.hpp"
#include "variants/nlist_hwy/kernels.hpp"

// Whether this pass compiles for AVX-512 (the few places that use its own instructions); the
// same definition each pass, read where HWY_TARGET is that pass's.
#define MPS_HWY_AVX512 (HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL)

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::CappedTag<double, 8>;
using DI = hn::RebindToSigned<D>;     // int64 lanes: gather indices
using DI32 = hn::Rebind<int32_t, D>;  // the lists' int32 indices, N of them
using V = hn::Vec<D>;
using M = hn::Mask<D>;

// The lanes below are written for any tag of at most 8 doubles (D here; cluster_hwy's 4-lane
// tag).

// The N lanes from p, of which `have` (>= 1) exist.
template <class Tag = D>
HWY_INLINE hn::Vec<Tag> load_lanes(const double* p, int have) {
  const Tag d;
  const int n = static_cast<int>(hn::Lanes(d));
  if (have >= n) return hn::LoadU(d, p);
  HWY_ALIGN double part[8] = {0};
  for (int l = 0; l < have; ++l) part[l] = p[l];
  return hn::Load(d, part);
}

// Stores the lanes of m (only lanes below `have` can be set) and touches no other: the lanes
// next to them may be another thread's (Highway's BlendedStore is a masked store, or lane by lane).
template <class Vec>
HWY_INLINE void store_lanes(Vec v, hn::Mask<hn::DFromV<Vec>> m, double* p, int have) {
  const hn::DFromV<Vec> d;
  const int n = static_cast<int>(hn::Lanes(d));
  if (have >= n) {
    hn::BlendedStore(v, m, d, p);
    return;
  }
  HWY_ALIGN double part[8];
  uint8_t bits[8] = {0};
  hn::Store(v, d, part);
  hn::StoreMaskBits(d, m, bits);
  for (int l = 0; l < have; ++l)
    if ((bits[0] >> l) & 1) p[l] = part[l];
}

// The lanes of `bits` (lane l of the vector: bit l) as a mask.
template <class Tag = D>
HWY_INLINE hn::Mask<Tag> mask_of(unsigned bits) {
  const Tag d;
  const uint8_t byte[8] = {static_cast<uint8_t>(bits), 0, 0, 0, 0, 0, 0, 0};
  return hn::LoadMaskBits(d, byte);
}

// The lane arithmetic below serves any vector type: double lanes here, nlist_hwy_mixed's float
// lanes (float_lanes-inl.h).

// sum + x on the lanes of m, sum elsewhere (as the AVX-512 masked add: no +0 added).
template <class Vec, class Mask>
HWY_INLINE Vec add_where(Mask m, Vec sum, Vec x) {
  return hn::IfThenElse(m, hn::Add(sum, x), sum);
}

// separation2 of pair_interactions.hpp lane by lane: (dx dx + dy dy) + dz dz, floored (NaN stays).
template <class Vec>
HWY_INLINE Vec separation2(Vec dx, Vec dy, Vec dz, Vec floor2) {
  const Vec d2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
  return hn::IfThenElse(hn::Lt(d2, floor2), floor2, d2);
}

// collision_pair of pair_interactions.hpp lane by lane on the lanes of m, du = u_i - u_j:
// approaching (f > 0) pairs add d f (collision_mass / r^2) to (rx, ry, rz), what is removed.
template <class Vec, class Mask>
HWY_INLINE void add_collision_pair(Mask m, Vec dx, Vec dy, Vec dz, Vec dist2, Vec du, Vec dv,
                                   Vec dw, Vec cm, Vec& rx, Vec& ry, Vec& rz) {
  Vec f = hn::Add(hn::Add(hn::Mul(du, dx), hn::Mul(dv, dy)), hn::Mul(dw, dz));
  m = hn::And(m, hn::Gt(f, hn::Zero(hn::DFromV<Vec>())));
  f = hn::Mul(f, hn::Div(cm, dist2));
  rx = add_where(m, rx, hn::Mul(dx, f));
  ry = add_where(m, ry, hn::Mul(dy, f));
  rz = add_where(m, rz, hn::Mul(dz, f));
}

// 1 / r. On AVX-512 as nlist_avx512: the 14-bit estimate (vrsqrt14pd; Highway 1.0.3 has no
// f64 estimate) refined by two Newton steps y <- y (3/2 - (r^2/2) y y), within 4 ulp, for a
// fraction of a square root and a division. Elsewhere the correctly rounded square root and
// division: the same bits on every target below AVX-512.
HWY_INLINE V inverse_distance(V dist2) {
  const D d;
#if MPS_HWY_AVX512
  const V half = hn::Mul(dist2, hn::Set(d, 0.5)), three_halves = hn::Set(d, 1.5);
  V y{_mm512_rsqrt14_pd(dist2.raw)};
  y = hn::Mul(y, hn::NegMulAdd(hn::Mul(half, y), y, three_halves));
  y = hn::Mul(y, hn::NegMulAdd(hn::Mul(half, y), y, three_halves));
  return y;
#else
  return hn::Div(hn::Set(d, 1.0), hn::Sqrt(dist2));
#endif
}

// weight_from_inverse: re (1/r) - 1 (the caller masks the cutoff).
template <class Vec>
HWY_INLINE Vec weight_from_inverse(Vec inv, Vec re) {
  return hn::Sub(hn::Mul(re, inv), hn::Set(hn::DFromV<Vec>(), 1.0));
}

// One slot of the padded lists for the N lanes from particle k (lanes l0 .. l0 + N - 1 of its
// group): the neighbours' sorted indices, the lanes holding a neighbour (not the padding),
// the separation and its square. References to the walk's own vectors, since SVE vectors are
// sizeless and cannot be members; inlined, the same code as a struct of values.
struct Slot {
  const hn::Vec<DI32>& idx32;
  const hn::Vec<DI>& idx;
  const M& live;
  const V &dx, &dy, &dz, &dist2;
};

// a[] of the neighbours idx32 (idx: the same, 64-bit) in the lanes of m (the others' values
// are not used). On AVX-512 a masked gather with the lists' 32-bit indices (Highway 1.0.3 has
// no masked gather): masked lanes load nothing, and a gather costs by the lanes it loads. On
// AVX2 four loads: AMD's vgatherdpd is slower than them (mps_gather_ceiling on a Zen 4 host:
// 1.9e9 doubles/s against 3.7e9 for SSE4's loads; the walks 25 % faster), Intel's about as
// fast. Elsewhere Highway's GatherIndex. Every lane but AVX-512's masked ones loads (a padding
// lane its own particle's value).
HWY_INLINE V gather_at(hn::Vec<DI32> idx32, hn::Vec<DI> idx, M m, const double* a) {
#if MPS_HWY_AVX512
  (void)idx;
  return V{_mm512_mask_i32gather_pd(_mm512_setzero_pd(), m.raw, idx32.raw, a, 8)};
#elif HWY_TARGET == HWY_AVX2
  (void)idx, (void)m;
  const __m128i i = idx32.raw;
  const __m128d lo =
      _mm_loadh_pd(_mm_load_sd(a + _mm_cvtsi128_si32(i)), a + _mm_extract_epi32(i, 1));
  const __m128d hi =
      _mm_loadh_pd(_mm_load_sd(a + _mm_extract_epi32(i, 2)), a + _mm_extract_epi32(i, 3));
  return V{_mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1)};
#else
  (void)idx32, (void)m;
  return hn::GatherIndex(D(), a, idx);
#endif
}

// a[] of the slot's neighbours in the lanes of m.
HWY_INLINE V gather(const Slot& b, M m, const double* a) {
  return gather_at(b.idx32, b.idx, m, a);
}

// The particles among the group's 8 that a kernel works for, as bits: fluid only, or every
// non-ghost; lanes past the live range never.
inline unsigned group_bits(const NlistState& s, int g, bool all) {
  unsigned bits = 0;
  const int k0 = 8 * g;
  for (int l = 0; l < 8 && k0 + l < s.live; ++l) {
    const int t = s.type[k0 + l];
    bits |= static_cast<unsigned>(all ? t != kGhost : t == kFluid) << l;
  }
  return bits;
}

using nlist_schedule::without_dry_walls;  // the lanes whose pressure is computed

// body(l0, lanes) for each vector of the group's 8 lanes holding some of `bits`.
template <class Body>
HWY_INLINE void for_each_vector(unsigned bits, Body&& body) {
  const int n = static_cast<int>(hn::Lanes(D()));
  for (int l0 = 0; l0 < 8; l0 += n) {
    const unsigned lanes = (bits >> l0) & ((1u << n) - 1);
    if (lanes) body(l0, lanes);
  }
}

// Inside a parallel region (nlist_schedule::prepare_claims first): body(g, l0, lanes) for each
// vector of a group's lanes holding fluid, by nlist_schedule::for_groups; no barrier after.
template <class Body>
HWY_INLINE void for_fluid_vectors(NlistState& s, Body&& body) {
  const int groups = (s.live + 7) / 8;
  nlist_schedule::for_groups(s, nlist_schedule::first_fluid_group(s), groups, [&](int g) HWY_ATTR {
    for_each_vector(group_bits(s, g, false),
                    [&](int l0, unsigned lanes) HWY_ATTR { body(g, l0, lanes); });
  });
}

// The fluid's vectors in a parallel region of their own: body(g, l0, lanes) for each vector of
// a group's lanes holding fluid.
template <class Body>
HWY_INLINE void walk_fluid_vectors(NlistState& s, Body&& body) {
  nlist_schedule::prepare_claims(s, omp_get_max_threads());
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel
    for_fluid_vectors(s, body);
  }
}

// Walks the padded lists of lanes l0 .. l0 + N - 1 of group g, one slot at a time: the lanes in
// `lanes` whose slot holds a neighbour are live; coordinates gathered.
template <class F>
HWY_INLINE void for_each_slot(const NlistState& s, int g, int l0, unsigned lanes, F&& f) {
  const D d;
  const DI di;
  const DI32 di32;
  const int k = 8 * g + l0, have = static_cast<int>(s.size()) - k;
  const double *const x = s.x.data(), *const y = s.y.data(), *const z = s.z.data();
  const V xi = load_lanes(x + k, have), yi = load_lanes(y + k, have), zi = load_lanes(z + k, have);
  const hn::Vec<DI> self = hn::Iota(di, k);
  const V floor2 = hn::Set(d, s.params.min_dist2);
  const M targets = mask_of(lanes & (s.lane_mask >> l0));
  const int* slot = s.ell.data() + s.ell_offset[g] + l0;
  for (int t = 0, slots = s.ell_length[g]; t < slots; ++t, slot += 8) {
    const hn::Vec<DI32> idx32 = hn::LoadU(di32, slot);
    const hn::Vec<DI> idx = hn::PromoteTo(di, idx32);
    const M live = hn::And(targets, hn::RebindMask(d, hn::Ne(idx, self)));
    const V dx = hn::Sub(gather_at(idx32, idx, live, x), xi);
    const V dy = hn::Sub(gather_at(idx32, idx, live, y), yi);
    const V dz = hn::Sub(gather_at(idx32, idx, live, z), zi);
    const V dist2 = separation2(dx, dy, dz, floor2);
    f(Slot{idx32, idx, live, dx, dy, dz, dist2});
  }
}

}  // namespace
}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // MPS_NLIST_HWY_LANES_INL_H_
