// aos_serial: registry entry for the reference solver (textbook AoS, linked-list buckets, serial).
#include <cmath>

#include "variants/aos_serial/kernels.hpp"
#include "variants/solver.hpp"

namespace mps {
namespace {

class AosSerialSolver final : public Solver {
 public:
  explicit AosSerialSolver(const Params& p) { s_.params = p; }
  void load(const ParticleSet& state) override { s_.load(state); }
  const ParticleSet& canonical() override { return s_.p; }
  void run(Kernel k) override { kFunctions[index(k)](s_); }

  std::optional<Instability> check_stability() const override {
    const double c2 = s_.params.sound_speed * s_.params.sound_speed;
    const double* x = s_.p.pos.data();
    const double* u = s_.p.vel.data();
    for (std::size_t i = 0; i < s_.p.size(); ++i) {
      if (s_.p.type[i] == kWall) continue;
      const double* xi = x + 3 * i;
      const double* ui = u + 3 * i;
      // A ghost keeps the position where it left: non-finite means it left by blowing up.
      if (!std::isfinite(xi[0]) || !std::isfinite(xi[1]) || !std::isfinite(xi[2]))
        return Instability{static_cast<long>(i), "position is not finite"};
      if (s_.p.type[i] == kGhost) continue;
      if (!std::isfinite(ui[0]) || !std::isfinite(ui[1]) || !std::isfinite(ui[2]))
        return Instability{static_cast<long>(i), "velocity is not finite"};
      const double speed2 = ui[0] * ui[0] + ui[1] * ui[1] + ui[2] * ui[2];
      if (speed2 > c2)
        return Instability{static_cast<long>(i), "speed " + std::to_string(std::sqrt(speed2)) +
                                  " m/s exceeds the sound speed " +
                                  std::to_string(s_.params.sound_speed) + " m/s"};
    }
    return std::nullopt;
  }
  std::size_t ghost_count() const override { return s_.p.count(kGhost); }

 private:
  static constexpr std::array<void (*)(AosState&), kKernelCount> kFunctions = {
#define MPS_KERNEL_FN(id, ...) &aos_serial::id,
      MPS_KERNELS(MPS_KERNEL_FN)
#undef MPS_KERNEL_FN
  };
  AosState s_;
};

}  // namespace

VariantEntry aos_serial_entry() {
  VariantEntry e{};
  e.info = {"aos_serial", "AoS", "serial", "scalar", "fp64",
            "Reference: the textbook's EMPS code ported as it is; AoS Pos[3i+k], linked-list "
            "buckets, double precision, one thread."};
  e.make = [](const Params& p, const SolverOptions&) -> std::unique_ptr<Solver> {
    return std::make_unique<AosSerialSolver>(p);
  };
  e.availability = [] { return Availability{}; };
  for (const auto& k : kKernels) e.implemented_by[index(k.id)] = k.id;
  e.implemented_by[index(Kernel::pressure_output)] = Kernel::pressure;
  return e;
}

}  // namespace mps
