// soa_avx512 states: one array per component (x[], y[], z[], u[], ...) and a cell list, in
// double (soa_avx512) or with float mirrors for 16 float lanes (soa_avx512_fp32, _mixed).
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/aligned.hpp"
#include "variants/common/fault.hpp"
#include "variants/common/float_mode.hpp"
#include "variants/common/soa_state.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

struct SoaState : SoaArrays {
  unsigned char lane_mask;  // 0xFF; see variants/common/fault.hpp

  SoaState(const Params& prm, const SolverOptions&) : SoaArrays(prm), lane_mask(simd_lane_mask()) {}
  void load(const ParticleSet& s);
  void store_pressure(std::size_t i, double value) { p[i] = value; }
  void mirror(std::size_t) {}  // no copies to refresh: the kernels gather these arrays
  // What the neighbour loops gather and splat (the double arrays themselves), in what lanes,
  // and the precision of their per-particle results.
  using Lane = double;
  using Result = double;
  const double* lane_u() const { return u.data(); }
  const double* lane_v() const { return v.data(); }
  const double* lane_w() const { return w.data(); }
  const double* lane_p() const { return p.data(); }
};

// soa_avx512_fp32 and soa_avx512_mixed: the same arrays and cell list, plus float mirrors of
// what the neighbour loops gather 16 at a time (velocities, pressure; in fp32 the positions
// too). fp32 keeps the whole state in float; mixed keeps positions and velocities in double and
// takes each candidate's coordinates relative to particle i in double before rounding to float.
template <FloatMode M>
struct SoaFloatState : SoaArrays {  // in fp32 every value of the double arrays is a float
  AlignedVector<float> xf, yf, zf, uf, vf, wf, pf;  // the gathered mirrors (xf.. fp32 only)
  unsigned short lane_mask;                         // 0xFFFF; see variants/common/fault.hpp

  SoaFloatState(const Params& prm, const SolverOptions&)
      : SoaArrays(prm), lane_mask(simd_lane_mask16()) {}
  void load(const ParticleSet& s);
  // Particle i's pressure and its mirror.
  void store_pressure(std::size_t i, double value) {
    p[i] = value;
    pf[i] = static_cast<float>(p[i]);
  }
  using Lane = float;
  using Result = Real<M>;  // float in fp32, double in mixed
  const float* lane_u() const { return uf.data(); }
  const float* lane_v() const { return vf.data(); }
  const float* lane_w() const { return wf.data(); }
  const float* lane_p() const { return pf.data(); }
  // After particle i's position or velocity changed: its mirrors.
  void mirror(std::size_t i) {
    uf[i] = static_cast<float>(u[i]), vf[i] = static_cast<float>(v[i]),
    wf[i] = static_cast<float>(w[i]);
    if constexpr (M == FloatMode::fp32)
      xf[i] = static_cast<float>(x[i]), yf[i] = static_cast<float>(y[i]),
      zf[i] = static_cast<float>(z[i]);
  }
};

}  // namespace mps
