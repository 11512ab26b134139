// Kernel-by-kernel comparison with the brute-force reference.
#include "harness/kernel_check.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

namespace {
// floor: a scale below which differences are round-off by construction.
double max_relative(const std::vector<double>& got, const std::vector<double>& want,
                    double floor = 0.0) {
  double scale = floor, diff = 0.0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    scale = std::max(scale, std::abs(want[i]));
    diff = std::max(diff, std::abs(got[i] - want[i]));
  }
  return scale > 0 ? diff / scale : diff;
}
}  // namespace

std::vector<KernelDifference> compare_with_reference(const VariantEntry& variant,
                                                     const reference::Cloud& cloud) {
  struct Case {
    Kernel kernel;
    void (*reference)(ParticleSet&, const Params&);
    const char* field;
  };
  const Case cases[] = {
      {Kernel::viscosity, reference::viscosity, "acceleration"},
      {Kernel::update1, reference::update1, "position"},
      {Kernel::collision, reference::collision, "velocity"},
      {Kernel::pressure, reference::pressure, "pressure"},
      {Kernel::pressure_gradient, reference::pressure_gradient, "acceleration"},
      {Kernel::update2, reference::update2, "position"},
      {Kernel::pressure_output, reference::pressure, "pressure"},
  };
  std::vector<KernelDifference> out;
  for (const Case& c : cases) {
    auto solver = variant.make(cloud.params, SolverOptions{});
    solver->load(cloud.state);
    solver->run(Kernel::bucket);
    solver->run(c.kernel);
    const ParticleSet& got = solver->canonical();
    ParticleSet want = cloud.state;
    c.reference(want, cloud.params);
    const std::string field = c.field;
    double d = field == "acceleration" ? max_relative(got.acc, want.acc)
               : field == "velocity"   ? max_relative(got.vel, want.vel)
               // P = rho A2 (n - n0) cancels two numbers of size n0, so its round-off scales
               // with rho A2 n0 = rho c^2, not with P (on a perfect lattice P is round-off).
               : field == "pressure"
                   ? max_relative(got.prs, want.prs,
                                  cloud.params.density * cloud.params.A2 * cloud.params.n0)
                                       : std::max(max_relative(got.pos, want.pos),
                                                  max_relative(got.vel, want.vel));
    out.push_back({c.kernel, field, d, got.type == want.type});
  }
  return out;
}

}  // namespace mps
