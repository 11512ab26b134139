// nlist_hwy_mixed viscosity (VscTrm): two list slots a step on float lanes, positions and
// velocities read as float pairs (3 gathers per slot instead of 6 on AVX2 and AVX-512), w from
// a float 1/r; the sums folded and scaled in double.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy_mixed/viscosity.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy_mixed/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy_mixed::HWY_NAMESPACE {

void viscosity_on(NlistHwyMixedState& s) {
  ensure_pairs(s, true);
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  fp64::walk_fluid_vectors(s, [&](int g, int l0, unsigned lanes) HWY_ATTR {
    const DF d;
    const int k = 8 * g + l0;
    const VF re = hn::Set(d, static_cast<float>(p.re)), re2 = hn::Set(d, static_cast<float>(p.re2));
    const VF ui = own_first(s.uv.data(), k), vi = own_second(s.uv.data(), k);
    const VF wi = own_second(s.zw.data(), k);
    VF sx = hn::Zero(d), sy = sx, sz = sx;
    for_each_slot_pair(s, g, l0, lanes, s.zw.data(), [&](const Slots& b) HWY_ATTR {
      const MF m = hn::And(b.live, hn::Lt(b.dist2, re2));
      VF uj, vj;
      gather_pairs(b, m, s.uv.data(), uj, vj);
      // viscosity_pair_from_inverse lane by lane: s += (u_j - u_i) w.
      const VF w = weight_from_inverse(m, inverse_distance(b.dist2), re);
      sx = add_where(m, sx, hn::Mul(hn::Sub(uj, ui), w));
      sy = add_where(m, sy, hn::Mul(hn::Sub(vj, vi), w));
      sz = add_where(m, sz, hn::Mul(hn::Sub(b.second, wi), w));
    });
    const M fluid = fp64::mask_of(lanes);
    const V a1 = hn::Set(D(), p.A1);
    fp64::store_lanes(hn::Mul(fold_to_double(sx), a1), fluid, s.ax.data() + k, n - k);
    fp64::store_lanes(hn::Mul(fold_to_double(sy), a1), fluid, s.ay.data() + k, n - k);
    fp64::store_lanes(hn::Mul(fold_to_double(sz), a1), fluid, s.az.data() + k, n - k);
  });
}

}  // namespace mps::nlist_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy_mixed, NlistHwyMixedState, viscosity)
#endif
