// soa_avx512_float state: soa_avx512's arrays and cell list, plus float mirrors of what the
// neighbour loops gather 16 at a time (velocities, pressure; in fp32 the positions too). fp32
// keeps the whole state in float; mixed keeps positions and velocities in double and takes
// each candidate's coordinates relative to particle i in double before rounding to float.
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
