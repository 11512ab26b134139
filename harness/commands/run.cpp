// mps run: one simulation of a scene, its timing summary, frames and run record on request.
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "harness/choice.hpp"
#include "harness/commands/command.hpp"
#include "harness/context.hpp"
#include "harness/progress.hpp"
#include "harness/run_record.hpp"
#include "harness/safe_io.hpp"
#include "harness/scene_info.hpp"
#include "harness/simulation.hpp"
#include "harness/vtu_writer.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"

namespace mps::commands {

namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string scene, variant = "aos_serial", tuning, output, json_file, isa;
  bool overwrite = false;
  int threads = 1, bucket_capacity = 0;
  long steps = -1, every = -1;
  double time = -1;
};

long steps_asked(const RunArgs& a, const Scene& s) {
  if (a.steps >= 0 && a.time >= 0) throw BadInput("give --steps or --time, not both");
  long steps = s.steps();
  if (a.steps >= 0) steps = a.steps;
  if (a.time >= 0) {
    steps = std::lround(a.time / s.dt);
    if (std::abs(steps * s.dt - a.time) > 1e-9 * std::max(1.0, a.time))
      throw BadInput("--time " + std::to_string(a.time) +
                     " is not a whole number of steps (dt = " + std::to_string(s.dt) + " s)");
  }
  if (steps < 1) throw BadInput("--steps/--time must give at least one step");
  return steps;
}

// Where the run will write is checked before it runs, not after.
void check_destinations(const RunArgs& a, const Scene& s) {
  if (!a.output.empty()) {
    if (const std::string why = writable_directory_problem(a.output); !why.empty())
      throw BadInput("--output: " + why);
    const auto old = series_files(a.output, s.name);
    if (!old.empty() && !a.overwrite)
      throw BadInput("--output " + a.output + " already holds " + std::to_string(old.size()) +
                     " file(s) of a " + s.name + " series (" + old.front().filename().string() +
                     "): frames of two runs would mix; give an empty directory, or --overwrite to "
                     "remove them first");
    for (const auto& f : old) fs::remove(f);
  }
  if (!a.json_file.empty()) {
    const fs::path given(a.json_file);
    const fs::path parent = given.parent_path().empty() ? fs::path(".") : given.parent_path();
    if (fs::is_directory(given)) throw BadInput("--json " + a.json_file + " is a directory");
    if (!fs::is_directory(parent))
      throw BadInput("--json " + a.json_file + ": directory " + parent.string() +
                     " does not exist");
    if (access(parent.c_str(), W_OK | X_OK) != 0)
      throw BadInput("--json " + a.json_file + ": cannot write in " + parent.string() + ": " +
                     std::strerror(errno));
  }
}

void print_summary(const SolverChoice& choice, const Scene& s, const Params& params,
                   const RunResult& r, long steps, const Solver& solver) {
  const double particle_steps = static_cast<double>(r.particles) * r.steps_done;
  const double kernel_total = r.kernels.total();
  std::printf("%s on %s: %ld of %ld steps (t = %.4f s), %zu particles\n", choice.label().c_str(),
              s.name.c_str(), r.steps_done, steps, r.steps_done * params.dt, r.particles);
  std::printf("wall %.3f s (kernels %.3f s, guard %.3f s, output %.3f s)\n", r.wall_seconds,
              kernel_total, r.guard_seconds, r.output_seconds);
  std::printf("  %-18s %10s %7s %10s\n", "kernel", "seconds", "share", "calls");
  for (const auto& k : kKernels) {
    const double sec = r.kernels.seconds[index(k.id)];
    std::printf("  %-18s %10.3f %6.1f%% %10ld\n", std::string(k.name).c_str(), sec,
                kernel_total > 0 ? 100 * sec / kernel_total : 0.0, r.kernels.calls[index(k.id)]);
  }
  std::printf("%.3g particle-steps/s, %zu ghosts, checksum %016llx\n",
              r.wall_seconds > 0 ? particle_steps / r.wall_seconds : 0.0, r.ghosts,
              static_cast<unsigned long long>(r.checksum));
  for (const auto& [counter, value] : solver.counters())
    std::printf("  %s: %g\n", counter.c_str(), value);
  if (!r.pvd.empty()) std::printf("ParaView series: %s\n", r.pvd.string().c_str());
}

void report_stop(const RunResult& r, const Params& params) {
  if (r.instability) {
    const Instability& bad = *r.instability;
    const std::string particle =
        bad.particle == Instability::many ? "(many)" : std::to_string(bad.particle);
    std::fprintf(stderr, "UNSTABLE at step %ld (t = %.4f s): particle %s: %s\n%s%s\n",
                 r.unstable_step, r.unstable_step * params.dt, particle.c_str(), bad.reason.c_str(),
                 r.unstable_file.empty() ? "" : "last state written to ",
                 r.unstable_file.empty()
                     ? "the last state was not written (give --output DIR to keep it)"
                     : r.unstable_file.string().c_str());
  } else if (r.interrupted) {
    std::fprintf(stderr, "interrupted after step %ld\n", r.steps_done);
  }
}

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// The shared run record, with what only a single run tells: the steps asked for and done,
// guard and output times, the build and the OpenMP binding (a bench keeps the last two in
// context.json), and the instability as an object.
nlohmann::json record_of(const SolverChoice& choice, const Scene& s, const Params& params,
                         const RunResult& r, long steps, const Solver& solver,
                         const std::string& status) {
  RunRecordInput in{s.name, r.particles, &choice,         r.steps_done,     status,
                    &r,     &r,          r.unstable_step, solver.counters()};
  nlohmann::json j = run_record(in);
  j["steps_requested"] = steps;
  j["simulated_time"] = r.steps_done * params.dt;
  j["guard_seconds"] = r.guard_seconds;
  j["output_seconds"] = r.output_seconds;
  j["build"] = build_json();
  j["openmp"] = {{"OMP_PROC_BIND", env_or_empty("OMP_PROC_BIND")},
                 {"OMP_PLACES", env_or_empty("OMP_PLACES")},
                 {"set_by_harness", std::getenv("MPS_OMP_BINDING_SET") != nullptr}};
  if (r.instability)
    j["instability"] = {{"step", r.unstable_step},
                        {"particle", r.instability->particle},
                        {"reason", r.instability->reason},
                        {"state_file", r.unstable_file.string()}};
  return j;
}

int run_command(const RunArgs& a) {
  export_isa(a.isa);
  Scene s = load_scene(a.scene, scenes_dir());
  const SolverChoice choice = resolve_choice(a.variant, a.tuning, a.threads);
  const long steps = steps_asked(a, s);
  const long every = a.every > 0 ? a.every : s.output_every();
  check_destinations(a, s);

  ParticleSet particles = generate_particles(s);
  const Params params = make_params(s);
  SolverOptions options = choice.options();
  options.bucket_capacity = a.bucket_capacity;
  auto solver = choice.variant->make(params, options);
  solver->load(particles);

  RunSettings cfg;
  cfg.steps = steps;
  cfg.output_every = a.output.empty() ? 0 : every;
  cfg.output_dir = a.output;
  cfg.output_stem = s.name;
  cfg.progress = progress_wanted();
  cfg.stop = stop_on_signals();
  markers_init();
  RunResult r = run_simulation(*solver, params, cfg);
  markers_close();

  print_summary(choice, s, params, r, steps, *solver);
  report_stop(r, params);
  const std::string status = r.instability ? "unstable" : r.interrupted ? "interrupted" : "ok";
  if (!a.json_file.empty())
    replace_file(a.json_file,
                 record_of(choice, s, params, r, steps, *solver, status).dump(2) + "\n");
  if (r.instability) return kUnstable;
  if (r.interrupted) return kInterrupted;
  return kOk;
}

}  // namespace

Command add_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* sub = app.add_subcommand("run", "run a scene and print the timing summary");
  sub->add_option("--scene", a->scene, "scene name (in scenes/) or path")->required();
  sub->add_option("--variant", a->variant, "variant (default aos_serial; see mps list)");
  sub->add_option("--tuning", a->tuning,
                  "OpenMP schedule of the neighbour loops (default: the variant's, see mps list)");
  sub->add_option("--threads", a->threads, "OpenMP threads (default 1)")->check(kPositive);
  add_isa_option(*sub, a->isa);
  sub->add_option("--bucket-capacity", a->bucket_capacity,
                  "AoSoA slots per bucket to start with (default: from the initial state)")
      ->check(kPositive);
  sub->add_option("--steps", a->steps, "number of steps (default: the scene's end time)")
      ->check(kPositive);
  sub->add_option("--time", a->time, "simulated seconds instead of --steps")->check(kPositive);
  auto* output = sub->add_option("--output", a->output, "directory for ParaView .vtu/.pvd files");
  sub->add_option("--every", a->every, "output every K steps (default: the scene's interval)")
      ->check(kPositive)
      ->needs(output);
  sub->add_option("--json", a->json_file, "write the run record (JSON) to FILE");
  sub->add_flag("--overwrite", a->overwrite,
                "remove an earlier series of this scene from --output first")
      ->needs(output);
  return {sub, [a] { return run_command(*a); }};
}

}  // namespace mps::commands
