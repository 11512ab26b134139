// A Solver made of a layout's state and one function per kernel, from the kernel table.
#pragma once

#include <cmath>
#include <initializer_list>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "variants/common/openmp.hpp"
#include "variants/solver.hpp"

namespace mps {

// The stability guard on any layout: at(i) gives type and the position/velocity components.
template <class Access>
std::optional<Instability> find_instability(std::size_t n, double sound_speed, Access&& at) {
  const double c2 = sound_speed * sound_speed;
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = at(i);  // {type, x, y, z, u, v, w}
    if (p.type == kWall) continue;
    // A ghost keeps the position where it left: non-finite means it left by blowing up.
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return Instability{static_cast<long>(i), "position is not finite"};
    if (p.type == kGhost) continue;
    if (!std::isfinite(p.u) || !std::isfinite(p.v) || !std::isfinite(p.w))
      return Instability{static_cast<long>(i), "velocity is not finite"};
    const double speed2 = p.u * p.u + p.v * p.v + p.w * p.w;
    if (speed2 > c2)
      return Instability{static_cast<long>(i), "speed " + std::to_string(std::sqrt(speed2)) +
                                                   " m/s exceeds the sound speed " +
                                                   std::to_string(sound_speed) + " m/s"};
  }
  return std::nullopt;
}

struct ParticleView {
  int type;
  double x, y, z, u, v, w;
};

// The view of particle i in the canonical AoS arrays.
inline ParticleView view_of(const ParticleSet& p, std::size_t i) {
  const double* x = &p.pos[3 * i];
  const double* u = &p.vel[3 * i];
  return {p.type[i], x[0], x[1], x[2], u[0], u[1], u[2]};
}

// One function per kernel of the table (kernels/kernel_table.hpp) for a layout's State; a null
// entry is a kernel the layout leaves to its default (with_defaults).
template <class State>
using KernelFunctions = std::array<void (*)(State&), kKernelCount>;

// A table from the layout's own (kernel, function) pairs; the kernels not named stay null.
template <class State>
constexpr KernelFunctions<State> kernel_functions(
    std::initializer_list<std::pair<Kernel, void (*)(State&)>> own) {
  KernelFunctions<State> f{};
  for (const auto& [kernel, function] : own) f[index(kernel)] = function;
  return f;
}

// What a kernel a layout leaves out does: pressure_output (the textbook's second MkPrs, on
// output steps) runs the layout's pressure; relocate (filling AoSoA blocks) does nothing in a
// layout without blocks; a phase row (sort, list_build: timed inside another kernel's call,
// never called by the step) does nothing. Every other kernel is the layout's own: a table
// without one is a programming error, thrown when a solver is made.
template <class State>
KernelFunctions<State> with_defaults(KernelFunctions<State> f) {
  auto& pressure_output = f[index(Kernel::pressure_output)];
  if (!pressure_output) pressure_output = f[index(Kernel::pressure)];
  for (const auto& k : kKernels)
    if ((k.id == Kernel::relocate || k.phase) && !f[index(k.id)]) f[index(k.id)] = [](State&) {};
  for (const auto& k : kKernels)
    if (!f[index(k.id)]) throw std::logic_error("no function for kernel " + std::string(k.name));
  return f;
}

// The registry's note on each kernel a table leaves to its default, unless the entry has its own.
template <class State>
void describe_defaults(VariantEntry& e, const KernelFunctions<State>& f) {
  auto describe = [&](Kernel k, std::string_view how) {
    if (!f[index(k)] && e.sharing[index(k)].empty()) e.sharing[index(k)] = how;
  };
  describe(Kernel::pressure_output, "same code as pressure");
  describe(Kernel::relocate, "none: no AoSoA blocks to fill");
}

// State must provide: State(const Params&, const SolverOptions&), load(const ParticleSet&),
// const ParticleSet& canonical(), view(i) -> ParticleView, size(), ghost_count(), counters().
template <class State>
class TableSolver final : public Solver {
 public:
  TableSolver(const Params& p, const SolverOptions& o, const KernelFunctions<State>& f)
      : state_(p, o), options_(o), functions_(with_defaults(f)) {}
  void load(const ParticleSet& s) override { state_.load(s); }
  const ParticleSet& canonical() override { return state_.canonical(); }
  void run(Kernel k) override {
    if (options_.tuning.schedule != Schedule::none) apply_openmp(options_.threads, options_.tuning);
    functions_[index(k)](state_);
  }
  std::optional<Instability> check_stability() const override {
    // A layout may offer a quick filter over its own arrays; only a state it cannot clear
    // goes through the generic guard, which names the particle.
    if constexpr (requires { state_.certainly_stable(); })
      if (state_.certainly_stable()) return std::nullopt;
    return find_instability(state_.size(), state_.params.sound_speed,
                            [this](std::size_t i) { return state_.view(i); });
  }
  std::size_t ghost_count() const override { return state_.ghost_count(); }
  std::unique_ptr<Solver> clone() const override { return std::make_unique<TableSolver>(*this); }
  void assign(const Solver& other) override {
    state_ = dynamic_cast<const TableSolver&>(other).state_;
  }
  std::vector<std::pair<std::string, double>> counters() const override {
    return state_.counters();
  }

 private:
  State state_;
  SolverOptions options_;
  KernelFunctions<State> functions_;
};

// A variant's factory: an OpenMP variant asked for no tuning gets the default one.
template <class State>
std::unique_ptr<Solver> make_table_solver(const Params& p, SolverOptions o, bool tunable,
                                          const KernelFunctions<State>& f) {
  if (tunable && o.tuning == kSerialTuning) o.tuning = kDefaultTuning;
  return std::make_unique<TableSolver<State>>(p, o, f);
}

// A variant's factory over its kernel table F, for VariantEntry::make.
template <class State, const KernelFunctions<State>& F, bool Tunable>
std::unique_ptr<Solver> table_factory(const Params& p, const SolverOptions& o) {
  return make_table_solver<State>(p, o, Tunable, F);
}

// A kernel's registry note (VariantEntry::sharing).
struct KernelNote {
  Kernel kernel;
  std::string_view note;
};

inline Availability runs_everywhere() {
  return {};
}

// The registry entry of a variant over kernel table F: its line in `mps list`, its factory, whether
// this CPU runs it, and the notes on the kernels it shares or folds into others: a family's
// shared notes, then the variant's own (which win); the defaults' notes fill the kernels F
// leaves to TableSolver.
template <class State, const KernelFunctions<State>& F>
VariantEntry table_entry(const VariantInfo& info, Availability (*availability)(),
                         std::span<const KernelNote> shared,
                         std::initializer_list<KernelNote> own) {
  VariantEntry e{};
  e.info = info;
  e.make = info.tunable ? &table_factory<State, F, true> : &table_factory<State, F, false>;
  e.availability = availability;
  for (const KernelNote& n : shared) e.sharing[index(n.kernel)] = n.note;
  for (const KernelNote& n : own) e.sharing[index(n.kernel)] = n.note;
  describe_defaults(e, F);
  return e;
}

template <class State, const KernelFunctions<State>& F>
VariantEntry table_entry(const VariantInfo& info, Availability (*availability)(),
                         std::initializer_list<KernelNote> own = {}) {
  return table_entry<State, F>(info, availability, {}, own);
}

}  // namespace mps
