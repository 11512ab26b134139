// Kernel-by-kernel comparison with the brute-force reference, on every field of the state.
#include "harness/kernel_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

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

using ReferenceKernel = void (*)(ParticleSet&, const Params&);

// The brute-force reference of each kernel that has one (pressure_output is pressure's
// equation; the bucket build, relocation and the phases change no physics, and are checked
// through the kernels that walk what they make).
constexpr std::pair<Kernel, ReferenceKernel> kReferences[] = {
    {Kernel::viscosity, reference::viscosity},
    {Kernel::update1, reference::update1},
    {Kernel::collision, reference::collision},
    {Kernel::pressure, reference::pressure},
    {Kernel::pressure_output, reference::pressure},
    {Kernel::pressure_gradient, reference::pressure_gradient},
    {Kernel::update2, reference::update2},
};

ReferenceKernel reference_of(Kernel k) {
  for (const auto& [kernel, reference] : kReferences)
    if (kernel == k) return reference;
  throw std::logic_error("kernel_check: no brute-force reference for " + std::string(name(k)));
}

// acc_defined: false while acc holds collision's staged velocities (the textbook's scratch
// use), which last until the next kernel that writes an acceleration.
KernelDifference compare(Kernel k, int step, const ParticleSet& got, const ParticleSet& want,
                         const Params& p, bool acc_defined) {
  struct Field {
    const char* name;
    double diff;
  };
  std::vector<Field> fields = {
      {"position", max_relative(got.pos, want.pos)},
      {"velocity", max_relative(got.vel, want.vel)},
      // P = rho A2 (n - n0) cancels two numbers of size n0, so its round-off scales with
      // rho A2 n0 = rho c^2, not with P (on a perfect lattice P is round-off).
      {"pressure", max_relative(got.prs, want.prs, p.density * p.A2 * p.n0)},
  };
  if (acc_defined) fields.push_back({"acceleration", max_relative(got.acc, want.acc)});
  const Field worst = *std::max_element(fields.begin(), fields.end(),
                                        [](auto& a, auto& b) { return a.diff < b.diff; });
  return {k, step, worst.name, worst.diff, got.type == want.type};
}

}  // namespace

std::vector<KernelDifference> compare_with_reference(const VariantEntry& variant,
                                                     const reference::Cloud& cloud,
                                                     const SolverOptions& options) {
  std::vector<KernelDifference> out;
  for (const auto& info : kKernels) {
    // The bucket build, relocation and the phases make the layout the others walk; checked
    // through them.
    if (info.phase || info.id == Kernel::bucket || info.id == Kernel::relocate) continue;
    auto solver = variant.make(cloud.params, options);
    solver->load(cloud.state);
    solver->run(Kernel::bucket);
    solver->run(Kernel::relocate);
    solver->run(info.id);
    ParticleSet want = cloud.state;
    reference_of(info.id)(want, cloud.params);
    out.push_back(
        compare(info.id, 0, solver->canonical(), want, cloud.params, info.id != Kernel::collision));
  }
  return out;
}

std::vector<KernelDifference> compare_steps_with_reference(const VariantEntry& variant,
                                                           const reference::Cloud& cloud, int steps,
                                                           const SolverOptions& options) {
  std::vector<KernelDifference> out;
  auto solver = variant.make(cloud.params, options);
  solver->load(cloud.state);
  ParticleSet want = cloud.state;
  bool acc_defined = true;
  const double margin = cloud.params.bucket_edge - cloud.params.re;
  for (int step = 1; step <= steps; ++step) {
    const ParticleSet before = want;
    for (Kernel k : step_kernels(cloud.params)) {
      solver->run(k);
      if (k == Kernel::bucket || k == Kernel::relocate) continue;
      reference_of(k)(want, cloud.params);
      if (k == Kernel::collision) acc_defined = false;
      if (k == Kernel::viscosity || k == Kernel::update1 || k == Kernel::pressure_gradient ||
          k == Kernel::update2)
        acc_defined = true;
      out.push_back(compare(k, step, solver->canonical(), want, cloud.params, acc_defined));
    }
    // Lists built at the step's start stay complete only while nothing moves further than
    // the bucket margin; past that the brute force sees neighbours no bucket variant can.
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (want.type[i] != kFluid) continue;
      double d2 = 0;
      for (int a = 0; a < 3; ++a) d2 += std::pow(want.pos[3 * i + a] - before.pos[3 * i + a], 2);
      if (d2 >= margin * margin)
        throw std::invalid_argument("cloud particle " + std::to_string(i) +
                                    " moved further than the bucket margin in one step");
    }
    solver->run(Kernel::pressure_output);
    reference::pressure(want, cloud.params);
    out.push_back(compare(Kernel::pressure_output, step, solver->canonical(), want, cloud.params,
                          acc_defined));
  }
  return out;
}

}  // namespace mps
