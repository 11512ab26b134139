// build/mps_kernels: every kernel x variant x tuning x thread count under Google Benchmark, on
// a frozen dam-break state (dambreak_41352 at t = 0.3 s, made once by the reference, cached).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "harness/choice.hpp"
#include "harness/cost_model.hpp"
#include "harness/kernel_timer.hpp"
#include "harness/plan.hpp"
#include "harness/safe_io.hpp"
#include "harness/simulation.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"

namespace {

using namespace mps;
namespace fs = std::filesystem;

constexpr const char* kScene = "dambreak_41352";
constexpr long kFrozenStep = 600;  // t = 0.3 s at dt = 0.0005 s: the surge is under way

void write_state(const fs::path& file, const ParticleSet& s) {
  const std::uint64_t n = s.size();
  std::string bytes("MPSSTATE");
  auto put = [&bytes](const void* data, std::size_t size) {
    bytes.append(static_cast<const char*>(data), size);
  };
  put(&n, sizeof n);
  for (const auto* v : {&s.pos, &s.vel, &s.acc}) put(v->data(), 3 * n * sizeof(double));
  put(s.prs.data(), n * sizeof(double));
  put(s.type.data(), n * sizeof(int));
  replace_file(file, bytes);  // whole or not at all: a cache read later must not be half a state
}

bool read_state(const fs::path& file, std::size_t expected, ParticleSet& s) {
  std::ifstream in(file, std::ios::binary);
  char magic[8];
  std::uint64_t n = 0;
  if (!in.read(magic, 8) || std::string(magic, 8) != "MPSSTATE" ||
      !in.read(reinterpret_cast<char*>(&n), sizeof n) || n != expected)
    return false;
  s.resize(n);
  for (auto* v : {&s.pos, &s.vel, &s.acc})
    in.read(reinterpret_cast<char*>(v->data()), 3 * n * sizeof(double));
  in.read(reinterpret_cast<char*>(s.prs.data()), n * sizeof(double));
  in.read(reinterpret_cast<char*>(s.type.data()), n * sizeof(int));
  return static_cast<bool>(in);
}

struct Frozen {
  Params params;
  ParticleSet state;
};

const Frozen& frozen() {
  static const Frozen f = [] {
    const Scene scene = load_scene(kScene, fs::path(MPS_SOURCE_DIR) / "scenes");
    Frozen out{make_params(scene), generate_particles(scene)};
    const fs::path file =
        fs::path(MPS_BINARY_DIR) / (std::string("frozen_") + kScene + "_step600.bin");
    if (read_state(file, out.state.size(), out.state)) return out;
    std::fprintf(stderr,
                 "mps_kernels: making the frozen state (%s advanced %ld steps by aos_serial), "
                 "once, into %s ...\n",
                 kScene, kFrozenStep, file.string().c_str());
    const SolverChoice ref = resolve_choice("aos_serial", "", 1);
    auto solver = ref.variant->make(out.params, ref.options());
    solver->load(out.state);
    RunSettings cfg;
    cfg.steps = kFrozenStep;
    run_simulation(*solver, out.params, cfg);
    out.state = solver->canonical();
    write_state(file, out.state);
    return out;
  }();
  return f;
}

// Kernels that overwrite their own inputs; the others recompute their output from unchanged
// inputs and can be repeated as they are.
bool drifts(Kernel k) {
  return k == Kernel::update1 || k == Kernel::collision || k == Kernel::update2;
}

// The kernel call a variant does phase `phase`'s work in (kernels/phase.hpp) in a step after
// the first (a layout's first step sets up what later steps only update), found once per
// variant from the frozen state; nullopt when the variant never enters that phase.
std::optional<Kernel> caller_of_phase(const SolverChoice& choice, Kernel phase) {
  static std::map<std::pair<std::string, Kernel>, std::optional<Kernel>> found;
  const auto key = std::make_pair(choice.variant_name(), phase);
  if (const auto it = found.find(key); it != found.end()) return it->second;
  const Frozen& f = frozen();
  auto solver = choice.variant->make(f.params, choice.options());
  solver->load(f.state);
  for (Kernel k : kStepKernels) solver->run(k);
  std::optional<Kernel> caller;
  for (Kernel k : kStepKernels) {
    KernelTimes times;
    timed_run(*solver, k, times);
    if (!caller && times.calls[index(phase)] > 0) caller = k;
  }
  return found[key] = caller;
}

// A solver on the frozen state brought to where `call` runs in a step: the kernels before it,
// untimed.
std::unique_ptr<Solver> solver_before(const SolverChoice& choice, Kernel call) {
  const Frozen& f = frozen();
  auto solver = choice.variant->make(f.params, choice.options());
  solver->load(f.state);
  for (Kernel before : kStepKernels) {
    if (before == call) break;
    solver->run(before);
  }
  if (call == Kernel::pressure_output)
    for (Kernel rest : kStepKernels) solver->run(rest);
  return solver;
}

// Three calls of kernel `call` as the benchmark makes them (the state reset before each where
// the call changes it), each call's times.
std::array<KernelTimes, 3> three_calls(const SolverChoice& choice, Kernel call) {
  const std::unique_ptr<Solver> solver = solver_before(choice, call);
  const auto snapshot = solver->clone();
  std::array<KernelTimes, 3> out{};
  for (KernelTimes& times : out) {
    if (drifts(call)) solver->assign(*snapshot);
    timed_run(*solver, call, times);
  }
  return out;
}

// Whether kernel k of `choice`, called as the benchmark calls it, does next to nothing of its
// own: under 1 us a call, or under 2 % of the call beside the phases timed in rows of their own
// (kernels/phase.hpp). Such a row has no work to benchmark: its manual time would be about
// zero, and Google Benchmark would iterate ever longer to fill the minimum time.
bool folded_into_phases(const SolverChoice& choice, Kernel k) {
  double own = 0.0, phases = 0.0;
  for (const KernelTimes& times : three_calls(choice, k)) {
    own += times.seconds[index(k)];
    for (const auto& info : kKernels)
      if (info.phase) phases += times.seconds[index(info.id)];
  }
  return own < 3e-6 || (phases > 0.0 && own < 0.02 * (own + phases));
}

// Whether phase `phase` inside `call` works only now and then (a list kept until it expires):
// it takes under 1 us in at least one of three calls. Its benchmark would time next to
// nothing, as above; the full runs' rows hold its cost.
bool phase_only_now_and_then(const SolverChoice& choice, Kernel phase, Kernel call) {
  double least = 1.0;
  for (const KernelTimes& times : three_calls(choice, call))
    least = std::min(least, times.seconds[index(phase)]);
  return least < 1e-6;
}

// Times `k` (a kernel, or a phase inside `call`) with manual time: a kernel's iteration time
// leaves out the phases inside its call, a phase's is its own, as in a full run's rows.
void run_kernel(benchmark::State& st, SolverChoice choice, Kernel k, Kernel call) {
  const Frozen& f = frozen();
  const std::unique_ptr<Solver> solver = solver_before(choice, call);
  const auto work = count_work(solver->canonical(), f.params)[index(k)];
  const auto snapshot = solver->clone();
  for (auto _ : st) {
    if (drifts(call)) solver->assign(*snapshot);  // outside the manual time
    KernelTimes times;
    timed_run(*solver, call, times);
    st.SetIterationTime(times.seconds[index(k)]);
  }
  using C = benchmark::Counter;
  st.counters["particles_per_second"] = C(work.particles, C::kIsIterationInvariantRate);
  st.counters["pairs_per_second"] = C(work.pairs, C::kIsIterationInvariantRate);
  st.counters["candidates_per_second"] = C(work.candidates, C::kIsIterationInvariantRate);
  st.counters["flops_per_second"] = C(work.flops(), C::kIsIterationInvariantRate);
  st.counters["bytes_per_second"] = C(work.bytes(), C::kIsIterationInvariantRate);
  st.counters["threads"] = choice.threads;
}

bool neighbour_kernel(Kernel k) {
  return info(k).cost.radius != Radius::none;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<int> threads = {1};
  if (physical_cores() > 1) threads.push_back(physical_cores());
  // Tunings steer only the neighbour loops; the other kernels run with the default.
  const Plan every_tuning = make_plan({.variants = {},
                                       .tunings = {},
                                       .threads = threads,
                                       .isas = {},
                                       .every_tuning_by_default = true});
  const Plan default_tuning =
      make_plan({.variants = {}, .tunings = {}, .threads = threads, .isas = {}});
  for (const auto& k : kKernels) {
    const Plan& plan = neighbour_kernel(k.id) ? every_tuning : default_tuning;
    for (const SolverChoice& c : plan.configurations) {
      std::optional<Kernel> call = k.id;
      if (k.phase) call = caller_of_phase(c, k.id);
      if (!call) continue;  // this variant does no such work
      if (!k.phase && folded_into_phases(c, k.id)) {
        std::fprintf(stderr,
                     "mps_kernels: %s/%s not benchmarked: no work of its own there (see "
                     "its note in mps list)\n",
                     std::string(k.name).c_str(), c.label().c_str());
        continue;
      }
      if (k.phase && phase_only_now_and_then(c, k.id, *call)) {
        std::fprintf(stderr,
                     "mps_kernels: %s/%s not benchmarked: its work comes only in some steps "
                     "(see the full runs' row)\n",
                     std::string(k.name).c_str(), c.label().c_str());
        continue;
      }
      const std::string name = std::string(k.name) + "/" + c.label();
      benchmark::RegisterBenchmark(name.c_str(), run_kernel, c, k.id, *call)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
  markers_init();
  benchmark::RunSpecifiedBenchmarks();
  markers_close();
  benchmark::Shutdown();
  return 0;
}
