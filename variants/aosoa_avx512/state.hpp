// aosoa_avx512 states: the textbook AoS arrays, plus every bucket's particles relocated each
// step into AoSoA blocks of 8 doubles (x8 y8 z8, for positions and velocities), as in the
// paper, or of 16 floats (aosoa_avx512_fp32, aosoa_avx512_mixed).
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/aosoa_state.hpp"
#include "variants/common/fault.hpp"
#include "variants/common/float_mode.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

struct AosoaState : AosoaSlots<double, 8> {
  unsigned char lane_mask;  // 0xFF; see variants/common/fault.hpp

  AosoaState(const Params& prm, const SolverOptions& o);
  void load(const ParticleSet& s);
  std::vector<std::pair<std::string, double>> counters() const;
  using Lane = double;    // what the slots hold and the kernels' lanes compute in
  using Result = double;  // the precision of the per-particle results
  // What a slot stores for coordinate x (absolute, in double).
  static double block_coordinate(double x, int /*bucket*/, int /*axis*/) { return x; }

 private:
  int requested_capacity_;
};

// aosoa_avx512_fp32 and aosoa_avx512_mixed: the layout in single precision, blocks of 16 lanes
// (x16 y16 z16). fp32 keeps the whole state in float (the AoS arrays hold float values);
// mixed keeps positions and velocities in double and stores each slot's position relative to
// its bucket's corner, so pair arithmetic never sees the tank's distance from the origin.
template <FloatMode M>
struct AosoaFloatState : AosoaSlots<float, 16> {
  unsigned short lane_mask;  // 0xFFFF; see variants/common/fault.hpp
  using Lane = float;
  using Result = Real<M>;  // float in fp32, double in mixed

  AosoaFloatState(const Params& prm, const SolverOptions& o);
  void load(const ParticleSet& s);
  std::vector<std::pair<std::string, double>> counters() const;

  // The lower corner along axis a of the buckets with coordinate c on that axis.
  double corner_at(int c, int a) const {
    return params.domain_min[a] + (c - 1) * params.bucket_edge;
  }
  double corner(int b, int a) const {
    return corner_at(a == 0   ? b % params.nbx
                     : a == 1 ? b / params.nbx % params.nby
                              : b / params.nbxy,
                     a);
  }
  // What a slot of bucket b stores for coordinate x along axis a.
  float block_coordinate(double x, int b, int a) const {
    if constexpr (M == FloatMode::mixed)
      return static_cast<float>(x - corner(b, a));
    else
      return static_cast<float>(x);
  }

 private:
  int requested_capacity_;
};

}  // namespace mps
