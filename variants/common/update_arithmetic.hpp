// The updates' per-particle arithmetic (UpPcl1, UpPcl2) of the SoA and AoSoA AVX-512 layouts:
// each operand rounded to the state's per-particle precision R (double in fp64 and mixed; float
// in fp32, so that state stays in float), one component at a time, the result stored in double.
// Plain C++ with internal linkage: included by AVX-512 translation units.
#pragma once

#include "kernels/params.hpp"

namespace mps {
namespace {

template <class R>
struct UpdateArithmetic {
  R dt;
  R g[3];

  explicit UpdateArithmetic(const Params& p)
      : dt(static_cast<R>(p.dt)),
        g{static_cast<R>(p.gravity[0]), static_cast<R>(p.gravity[1]),
          static_cast<R>(p.gravity[2])} {}

  // UpPcl1: velocity component k becomes u + (a + g) dt, then the position x + u dt.
  double accelerated(double u, double a, int k) const {
    return static_cast<R>(u) + (static_cast<R>(a) + g[k]) * dt;
  }
  double moved(double x, double u) const { return static_cast<R>(x) + static_cast<R>(u) * dt; }

  // UpPcl2: u + a dt and x + a dt^2.
  double corrected_velocity(double u, double a) const {
    return static_cast<R>(u) + static_cast<R>(a) * dt;
  }
  double corrected_position(double x, double a) const {
    return static_cast<R>(x) + static_cast<R>(a) * dt * dt;
  }
};

}  // namespace
}  // namespace mps
