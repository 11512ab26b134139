// State comparison for mps check.
#include "harness/check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kernels/kernel_table.hpp"

namespace mps {

namespace {
double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (std::isnan(d)) return INFINITY;  // a NaN anywhere must fail
    m = std::max(m, d);
  }
  return m;
}
}  // namespace

double precision_scale(std::string_view precision) {
  if (precision == "fp64") return 1.0;
  if (precision == "fp32" || precision == "mixed") return 0x1p29;  // 2^-24 / 2^-53
  throw std::invalid_argument("unknown precision " + std::string(precision));
}

StateDifference compare_states(const ParticleSet& ref, const ParticleSet& s, double l0) {
  StateDifference d;
  if (ref.size() != s.size()) {  // a variant that lost or invented particles
    d.position_l0 = d.velocity = d.pressure = INFINITY;
    d.ghosts_equal = false;
    return d;
  }
  d.position_l0 = max_diff(ref.pos, s.pos) / l0;
  const double u = max_abs(ref.vel), p = max_abs(ref.prs);
  d.velocity = u > 0 ? max_diff(ref.vel, s.vel) / u : max_diff(ref.vel, s.vel);
  d.pressure = p > 0 ? max_diff(ref.prs, s.prs) / p : max_diff(ref.prs, s.prs);
  d.ghosts_equal = ref.type == s.type;
  d.checksum = checksum(s);
  return d;
}

bool within(const StateDifference& d, const CheckTolerances& t) {
  return d.ghosts_equal && d.position_l0 <= t.position_l0 && d.velocity <= t.velocity &&
         d.pressure <= t.pressure;
}

ParticleSet run_steps(const SolverChoice& c, const Params& params, const ParticleSet& initial,
                      long steps, int bucket_capacity,
                      std::vector<std::pair<std::string, double>>* counters) {
  SolverOptions o = c.options();
  o.bucket_capacity = bucket_capacity;
  auto solver = c.variant->make(params, o);
  solver->load(initial);
  const std::vector<Kernel> kernels = step_kernels(params);
  for (long s = 0; s < steps; ++s)
    for (Kernel k : kernels) solver->run(k);
  if (counters) *counters = solver->counters();
  return solver->canonical();
}

}  // namespace mps
