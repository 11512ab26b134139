// nlist_hwy's moves, once per Highway target: update1's (UpPcl1, in the sort's first pass) and
// update2's (UpPcl2), the reference's operations (kernels/reference.cpp) lane by lane in the same
// order, so the same bits; particles that leave the domain become ghosts.
#if defined(MPS_NLIST_HWY_MOVES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef MPS_NLIST_HWY_MOVES_INL_H_
#undef MPS_NLIST_HWY_MOVES_INL_H_
#else
#define MPS_NLIST_HWY_MOVES_INL_H_
#endif

#include <cmath>

#include "kernels/particles.hpp"
#include "variants/common/nlist_moves.hpp"
#include "variants/nlist_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {
namespace {

using nlist_moves::leave;  // a ghost at rest, far away

// outside_domain lane by lane, negated: inside where every bound holds (a NaN is outside).
// (Vectors one by one, not in arrays: SVE vectors are sizeless.)
HWY_INLINE M inside_domain(const Params& p, V x, V y, V z) {
  const D d;
  const auto within = [&](V at, int a) HWY_ATTR {
    return hn::And(hn::Le(at, hn::Set(d, p.domain_max[a])),
                   hn::Ge(at, hn::Set(d, p.domain_min[a])));
  };
  return hn::And(hn::And(hn::And(hn::Not(hn::FirstN(d, 0)), within(x, 0)), within(y, 1)),
                 within(z, 2));
}

// The lanes of m (from particle k) become ghosts: they left the domain (rare).
HWY_INLINE void leave_lanes(NlistState& s, int k, M m) {
  uint8_t bits[8] = {0};
  hn::StoreMaskBits(D(), m, bits);
  for (unsigned b = bits[0]; b; b &= b - 1) leave(s, k + __builtin_ctz(b));
}

// update1's move of the fluid lanes from k: u += (a + g) dt; x += u dt; a = 0.
HWY_INLINE void provisional_move_lanes(NlistState& s, int k, unsigned lanes) {
  const D d;
  const Params& p = s.params;
  const int have = static_cast<int>(s.size()) - k;
  const M fluid = mask_of(lanes);
  const V dt = hn::Set(d, p.dt);
  double* const velocity[3] = {s.u.data() + k, s.v.data() + k, s.w.data() + k};
  double* const position[3] = {s.x.data() + k, s.y.data() + k, s.z.data() + k};
  double* const acceleration[3] = {s.ax.data() + k, s.ay.data() + k, s.az.data() + k};
  const auto move = [&](int a) HWY_ATTR {  // axis a; returns the new coordinates
    const V gained =
        hn::Mul(hn::Add(load_lanes(acceleration[a], have), hn::Set(d, p.gravity[a])), dt);
    const V u = hn::Add(load_lanes(velocity[a], have), gained);
    store_lanes(u, fluid, velocity[a], have);
    const V moved = hn::Add(load_lanes(position[a], have), hn::Mul(u, dt));
    store_lanes(moved, fluid, position[a], have);
    store_lanes(hn::Zero(d), fluid, acceleration[a], have);
    return moved;
  };
  const V x = move(0), y = move(1), z = move(2);
  const M gone = hn::AndNot(inside_domain(p, x, y, z), fluid);
  if (!hn::AllFalse(d, gone)) leave_lanes(s, k, gone);
}

// update2's correction of the fluid lanes from k: u += a dt; x += (a dt) dt; a = 0; then each
// one's distance from where its list was built (moved_by); returns the largest of those that
// stay (a NaN is skipped, as by std::max).
HWY_INLINE double correct_lanes(NlistState& s, int k, unsigned lanes) {
  const D d;
  const int have = static_cast<int>(s.size()) - k;
  const M fluid = mask_of(lanes);
  const V dt = hn::Set(d, s.params.dt);
  double* const velocity[3] = {s.u.data() + k, s.v.data() + k, s.w.data() + k};
  double* const position[3] = {s.x.data() + k, s.y.data() + k, s.z.data() + k};
  double* const acceleration[3] = {s.ax.data() + k, s.ay.data() + k, s.az.data() + k};
  const double* const listed_at[3] = {s.x0.data() + k, s.y0.data() + k, s.z0.data() + k};
  V dist2 = hn::Zero(d);
  const auto correct = [&](int a) HWY_ATTR {  // axis a, in order; returns the new coordinates
    const V gained = hn::Mul(load_lanes(acceleration[a], have), dt);
    store_lanes(hn::Add(load_lanes(velocity[a], have), gained), fluid, velocity[a], have);
    const V moved = hn::Add(load_lanes(position[a], have), hn::Mul(gained, dt));
    store_lanes(moved, fluid, position[a], have);
    store_lanes(hn::Zero(d), fluid, acceleration[a], have);
    const V delta = hn::Sub(moved, load_lanes(listed_at[a], have));
    dist2 = hn::Add(dist2, hn::Mul(delta, delta));  // (dx dx + dy dy) + dz dz, as the scalar
    return moved;
  };
  const V x = correct(0), y = correct(1), z = correct(2);
  const M inside = inside_domain(s.params, x, y, z), stay = hn::And(fluid, inside),
          gone = hn::AndNot(inside, fluid);
  const V distance = hn::Sqrt(dist2);
  store_lanes(distance, stay, s.moved_by.data() + k, s.live - k);
  if (!hn::AllFalse(d, gone)) leave_lanes(s, k, gone);
  // The largest of the lanes that stay; a NaN is skipped, as by std::max.
  const V zero = hn::Zero(d),
          kept = hn::IfThenElse(hn::And(stay, hn::Gt(distance, zero)), distance, zero);
  return hn::GetLane(hn::MaxOfLanes(d, kept));
}

}  // namespace
}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // MPS_NLIST_HWY_MOVES_INL_H_
