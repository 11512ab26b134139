// build/mps: the suite's command line (info, run, validate).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/bench.hpp"
#include "harness/check.hpp"
#include "harness/choice.hpp"
#include "harness/context.hpp"
#include "harness/progress.hpp"
#include "harness/safe_io.hpp"
#include "harness/scene_info.hpp"
#include "harness/simulation.hpp"
#include "harness/sweep.hpp"
#include "harness/validate.hpp"
#include "harness/vtu_writer.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"
#include "variants/common/hwy_targets.hpp"
#include "variants/registry.hpp"

namespace {

using namespace mps;

const CLI::Validator kPositive(
    [](std::string& v) {
      try {
        return std::stod(v) > 0 ? std::string() : "must be > 0 (got " + v + ")";
      } catch (const std::exception&) {
        return "must be a number (got " + v + ")";
      }
    },
    "> 0");

std::string validation_groups() {
  std::string s;
  for (const auto& g : validation_group_list()) s += (s.empty() ? "" : ", ") + g;
  return s;
}
namespace fs = std::filesystem;

// The README lists these codes; tests/python/test_faults.py holds each to its cause.
enum Exit { kOk = 0, kFailedCheck = 1, kBadInput = 2, kUnstable = 3, kIoFailure = 4, kInterrupted = 130 };

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

fs::path env_dir(const char* var, const fs::path& fallback) {
  const char* v = std::getenv(var);
  return v ? fs::path(v) : fallback;
}
fs::path scenes_dir() { return env_dir("MPS_SCENES_DIR", fs::path(MPS_SOURCE_DIR) / "scenes"); }
fs::path data_dir() { return env_dir("MPS_DATA_DIR", fs::path(MPS_SOURCE_DIR) / "scenes" / "data"); }


int cmd_info(const std::string& scene_name, bool json) {
  Scene s = load_scene(scene_name, scenes_dir());
  ParticleSet p = generate_particles(s);
  SceneInfo info = scene_info(s, p);
  if (json)
    std::cout << to_json(s, info).dump(2) << "\n";
  else
    std::cout << to_text(s, info);
  return kOk;
}

struct RunArgs {
  std::string scene, variant = "aos_serial", tuning, output, json_file;
  bool overwrite = false;
  int threads = 1, bucket_capacity = 0;
  long steps = -1, every = -1;
  double time = -1;
};

int cmd_run(const RunArgs& a) {
  Scene s = load_scene(a.scene, scenes_dir());
  const SolverChoice choice = resolve_choice(a.variant, a.tuning, a.threads);
  const VariantEntry& v = *choice.variant;
  if (a.steps >= 0 && a.time >= 0) throw BadInput("give --steps or --time, not both");
  long steps = s.steps();
  if (a.steps >= 0) steps = a.steps;
  if (a.time >= 0) {
    steps = std::lround(a.time / s.dt);
    if (std::abs(steps * s.dt - a.time) > 1e-9 * std::max(1.0, a.time))
      throw BadInput("--time " + std::to_string(a.time) + " is not a whole number of steps (dt = " +
                     std::to_string(s.dt) + " s)");
  }
  if (steps < 1) throw BadInput("--steps/--time must give at least one step");
  const long every = a.every > 0 ? a.every : s.output_every();
  // Where the run will write is checked now, not after it.
  if (!a.output.empty()) {
    if (const std::string why = writable_directory_problem(a.output); !why.empty()) throw BadInput("--output: " + why);
    const auto old = series_files(a.output, s.name);
    if (!old.empty() && !a.overwrite)
      throw BadInput("--output " + a.output + " already holds " + std::to_string(old.size()) + " file(s) of a " +
                     s.name + " series (" + old.front().filename().string() +
                     "): frames of two runs would mix; give an empty directory, or --overwrite to remove them first");
    for (const auto& f : old) fs::remove(f);
  }
  if (!a.json_file.empty()) {
    const fs::path parent = fs::path(a.json_file).parent_path().empty() ? fs::path(".") : fs::path(a.json_file).parent_path();
    if (fs::is_directory(a.json_file)) throw BadInput("--json " + a.json_file + " is a directory");
    if (!fs::is_directory(parent)) throw BadInput("--json " + a.json_file + ": directory " + parent.string() + " does not exist");
    if (access(parent.c_str(), W_OK | X_OK) != 0)
      throw BadInput("--json " + a.json_file + ": cannot write in " + parent.string() + ": " + std::strerror(errno));
  }

  ParticleSet particles = generate_particles(s);
  const Params params = make_params(s);
  SolverOptions options = choice.options();
  options.bucket_capacity = a.bucket_capacity;
  auto solver = v.make(params, options);
  solver->load(particles);

  RunSettings cfg;
  cfg.steps = steps;
  cfg.output_every = a.output.empty() ? 0 : every;
  cfg.output_dir = a.output;
  cfg.output_stem = s.name;
  cfg.progress = progress_wanted();
  cfg.stop = &g_stop;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  markers_init();
  RunResult r = run_simulation(*solver, params, cfg);
  markers_close();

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
  for (const auto& [counter, value] : solver->counters())
    std::printf("  %s: %g\n", counter.c_str(), value);
  if (!r.pvd.empty()) std::printf("ParaView series: %s\n", r.pvd.string().c_str());

  std::string status = "ok";
  if (r.instability) {
    status = "unstable";
    std::fprintf(stderr, "UNSTABLE at step %ld (t = %.4f s): particle %s: %s\n%s%s\n", r.unstable_step,
                 r.unstable_step * params.dt,
                 r.instability->particle == Instability::many ? "(many)" : std::to_string(r.instability->particle).c_str(),
                 r.instability->reason.c_str(), r.unstable_file.empty() ? "" : "last state written to ",
                 r.unstable_file.empty() ? "the last state was not written (give --output DIR to keep it)"
                                         : r.unstable_file.string().c_str());
  } else if (r.interrupted) {
    status = "interrupted";
    std::fprintf(stderr, "interrupted after step %ld\n", r.steps_done);
  }

  if (!a.json_file.empty()) {
    nlohmann::json j = {
        {"scene", s.name},
        {"particles", r.particles},
        {"variant", choice.variant_name()},
        {"target", choice.target()},
        {"precision", v.info.precision},
        {"tuning", choice.tuning.name()},
        {"threads", choice.threads},
        {"steps_requested", steps},
        {"steps", r.steps_done},
        {"simulated_time", r.steps_done * params.dt},
        {"wall_seconds", r.wall_seconds},
        {"guard_seconds", r.guard_seconds},
        {"output_seconds", r.output_seconds},
        {"particle_steps_per_second", r.wall_seconds > 0 ? particle_steps / r.wall_seconds : 0.0},
        {"ghosts", r.ghosts},
        {"checksum", r.checksum},
        {"status", status},
        {"build", build_json()},
        {"openmp",
         {{"OMP_PROC_BIND", std::getenv("OMP_PROC_BIND") ? std::getenv("OMP_PROC_BIND") : ""},
          {"OMP_PLACES", std::getenv("OMP_PLACES") ? std::getenv("OMP_PLACES") : ""},
          {"set_by_harness", std::getenv("MPS_OMP_BINDING_SET") != nullptr}}},
    };
    for (const auto& k : kKernels) {
      j["kernel_seconds"][std::string(k.name)] = r.kernels.seconds[index(k.id)];
      j["kernel_calls"][std::string(k.name)] = r.kernels.calls[index(k.id)];
    }
    for (const auto& [counter, value] : solver->counters()) j["counters"][counter] = value;
    if (r.instability)
      j["instability"] = {{"step", r.unstable_step},
                          {"particle", r.instability->particle},
                          {"reason", r.instability->reason},
                          {"state_file", r.unstable_file.string()}};
    replace_file(a.json_file, j.dump(2) + "\n");
  }
  if (r.instability) return kUnstable;
  if (r.interrupted) return kInterrupted;
  return kOk;
}

struct ListArgs {
  bool json = false, untested = false;
  std::string names;  // "", "available" or "simd"
};

// One line: what this CPU cannot run, and why (the end of make test).
void print_untested(const nlohmann::json& catalogue) {
  std::map<std::string, std::string> by_reason;  // reason -> variants
  for (const auto& v : catalogue["variants"])
    if (!v["available"].get<bool>()) (by_reason[v["reason"].get<std::string>()] += " ") += v["name"].get<std::string>();
  std::string line;
  // Highway targets compiled in that this CPU (or MPS_FORCE_NO_AVX512) does not run.
  std::string targets;
  const auto runnable = runnable_hwy_targets();
  for (const HwyTarget& t : compiled_hwy_targets())
    if (std::none_of(runnable.begin(), runnable.end(), [&](const HwyTarget& r) { return r.bit == t.bit; }))
      targets += " " + t.name;
  if (!targets.empty()) line = "Highway targets" + targets + " (not run by this CPU)";
  if (catalogue.contains("not_built")) {  // not compiled for this processor at all
    std::string folders;
    for (const auto& f : catalogue["not_built"]["folders"]) folders += " " + f.get<std::string>();
    line += (line.empty() ? "" : "; ") + folders.substr(1) + " (" + catalogue["not_built"]["reason"].get<std::string>() + ")";
  }
  if (by_reason.empty() && line.empty()) {
    std::printf("Not tested on this CPU: nothing (every variant and Highway target ran here).\n");
    return;
  }
  for (const auto& [reason, names] : by_reason) line += (line.empty() ? "" : "; ") + names.substr(1) + " (" + reason + ")";
  std::printf("Not tested on this CPU: %s.\n", line.c_str());
}

int cmd_list(const ListArgs& a) {
  const nlohmann::json j = catalogue_json();
  if (a.untested) {
    print_untested(j);
    return kOk;
  }
  if (!a.names.empty()) {  // one name a line, for scripts
    for (const auto& v : j["variants"])
      if (v["available"].get<bool>() && (a.names == "available" || v["isa"] != "scalar"))
        std::printf("%s\n", v["name"].get<std::string>().c_str());
    return kOk;
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return kOk;
  }
  std::printf("kernels (in step order):");
  for (const auto& k : kKernels) std::printf(" %s", std::string(k.name).c_str());
  std::printf("\n\n");
  for (const auto& v : j["variants"]) {
    std::printf("%-20s %-8s %-7s %-9s %-6s %s\n", v["name"].get<std::string>().c_str(),
                v["layout"].get<std::string>().c_str(), v["parallelism"].get<std::string>().c_str(),
                v["isa"].get<std::string>().c_str(), v["precision"].get<std::string>().c_str(),
                v["available"].get<bool>() ? "available"
                                           : ("UNAVAILABLE: " + v["reason"].get<std::string>()).c_str());
    std::printf("    %s\n", v["description"].get<std::string>().c_str());
    std::string t;
    for (const auto& n : v["tunings"]) t += " " + n.get<std::string>();
    std::printf("    tunings:%s (default %s)\n", t.c_str(), v["default_tuning"].get<std::string>().c_str());
    if (v.contains("targets")) {
      std::string names;
      for (const auto& n : v["targets"]) names += " " + n.get<std::string>();
      std::printf("    Highway target: %s (this CPU runs:%s; --isa or MPS_ISA picks another)\n",
                  v["target"].get<std::string>().c_str(), names.c_str());
    }
    for (const auto& [k, how] : v["kernels"].items())
      if (how != "own") std::printf("    %-18s %s\n", k.c_str(), how.get<std::string>().c_str());
  }
  if (j.contains("not_built")) {
    std::string folders;
    for (const auto& f : j["not_built"]["folders"]) folders += " " + f.get<std::string>();
    std::printf("\n%s:%s\n", j["not_built"]["reason"].get<std::string>().c_str(), folders.c_str());
  }
  return kOk;
}

struct CheckArgs {
  std::string scene = "dambreak_41352";
  long steps = 20;
  std::vector<std::string> variants, tunings;
  std::vector<int> threads;
  std::vector<std::string> isas;  // dispatched variants' targets (default: every one this CPU runs)
  int bucket_capacity = 0;
};

int cmd_check(const CheckArgs& a) {
  Scene s = load_scene(a.scene, scenes_dir());
  const Params params = make_params(s);
  const ParticleSet initial = generate_particles(s);
  std::vector<int> threads = a.threads;
  if (threads.empty()) {
    threads = {1};
    if (physical_cores() > 1) threads.push_back(physical_cores());
  }
  std::vector<SolverChoice> runs;
  std::vector<std::string> skipped;
  for (const auto& v : variants()) {
    if (!a.variants.empty() && std::find(a.variants.begin(), a.variants.end(), v.info.name) == a.variants.end()) continue;
    if (Availability av = v.availability(); !av.available) {
      skipped.push_back(std::string(v.info.name) + ": " + av.reason);
      continue;
    }
    for (const Tuning& t : tunings_of(v)) {
      if (!a.tunings.empty() && v.info.tunable &&
          std::find(a.tunings.begin(), a.tunings.end(), t.name()) == a.tunings.end())
        continue;
      for (int n : threads) {
        if (!v.info.tunable && n != 1) continue;
        for (const std::string& isa : targets_to_run(v, a.isas, true))
          runs.push_back(resolve_choice(std::string(v.info.name), t.name(), n, isa));
      }
    }
  }
  for (const auto& name : a.variants) resolve_choice(name, "", 1);  // unknown or unavailable: exit 2
  for (const auto& name : a.tunings)
    if (!tuning_from_name(name) || name == kSerialTuning.name())
      throw BadInput("unknown tuning '" + name + "' (see mps list)");
  if (runs.empty()) throw BadInput("nothing to check: no available variant matches");
  const CheckTolerances tol = CheckTolerances::for_steps(a.steps);
  std::printf("mps check: %s, %ld steps from the same initial state, against aos_serial\n",
              s.name.c_str(), a.steps);
  std::printf("tolerances: position %.0e l0, velocity %.0e and pressure %.0e of the field's "
              "largest value, identical ghost set (fp64; x%.3g for float pair arithmetic: fp32, "
              "mixed)\n\n",
              tol.position_l0, tol.velocity, tol.pressure, precision_scale("fp32"));
  const SolverChoice reference = resolve_choice("aos_serial", "", 1);
  const ParticleSet ref = run_steps(reference, params, initial, a.steps);
  if (a.steps > 60)
    std::printf("note: over %ld steps round-off grows and the bounds grow with it; beyond about 60 "
                "steps they no longer resolve a single dropped lane in one step\n",
                a.steps);
  std::printf("%-40s %11s %11s %11s %7s %17s %s\n", "variant/tuning/threads", "pos/l0", "velocity",
              "pressure", "ghosts", "checksum", "");
  std::printf("%-40s %11s %11s %11s %7s %016llx %s\n", reference.label().c_str(), "-", "-", "-", "-",
              static_cast<unsigned long long>(checksum(ref)), "reference");
  int failed = 0;
  for (const SolverChoice& c : runs) {
    std::vector<std::pair<std::string, double>> counters;
    const ParticleSet got = run_steps(c, params, initial, a.steps, a.bucket_capacity, &counters);
    const StateDifference d = compare_states(ref, got, params.l0);
    const bool ok = within(d, CheckTolerances::for_steps(a.steps, c.variant->info.precision));
    failed += ok ? 0 : 1;
    std::printf("%-40s %11.2e %11.2e %11.2e %7s %016llx %s", c.label().c_str(), d.position_l0,
                d.velocity, d.pressure, d.ghosts_equal ? "same" : "DIFFER",
                static_cast<unsigned long long>(d.checksum), ok ? "PASS" : "FAIL");
    for (const auto& [k, v] : counters)
      if (k == "bucket_overflows" && v > 0) std::printf("  (%g bucket overflows handled)", v);
    std::printf("\n");
    std::fflush(stdout);
  }
  for (const auto& sk : skipped) std::printf("%-40s unavailable: %s\n", sk.substr(0, sk.find(':')).c_str(), sk.substr(sk.find(':') + 2).c_str());
  std::printf("%zu passed, %d failed\n", runs.size() - failed, failed);
  return failed ? kFailedCheck : kOk;
}

int cmd_validate(bool quick, const std::string& variant, int threads,
                 const std::vector<std::string>& only) {
  resolve_choice(variant, "", threads);
  ValidateOptions o;
  o.threads = threads;
  o.only = only;
  o.quick = quick;
  o.scenes_dir = scenes_dir();
  o.data_dir = data_dir();
  o.variant = variant;
  o.progress = progress_wanted();
  int failed = 0;
  o.report = [&failed](const CheckResult& r) {
    std::printf("%s  %s\n      %s\n      bound: %s\n", r.pass ? "PASS" : "FAIL", r.name.c_str(),
                r.figure.c_str(), r.bound.c_str());
    if (!r.detail.empty()) std::printf("%s", r.detail.c_str());
    std::fflush(stdout);
    failed += r.pass ? 0 : 1;
  };
  std::vector<CheckResult> all = validate(o);
  std::printf("%zu passed, %d failed\n", all.size() - failed, failed);
  return failed ? kFailedCheck : kOk;
}

}  // namespace

// OpenMP threads drift onto one core unless bound, and libgomp reads its environment when it
// loads, before main: so when OMP_PROC_BIND or OMP_PLACES is unset, set close/cores and start
// again, recording that the harness chose them.
void bind_openmp_threads(char** argv) {
  if (std::getenv("OMP_PROC_BIND") && std::getenv("OMP_PLACES")) return;
  if (std::getenv("MPS_OMP_BINDING_SET")) return;  // already re-executed once
  if (!std::getenv("OMP_PROC_BIND")) setenv("OMP_PROC_BIND", "close", 1);
  if (!std::getenv("OMP_PLACES")) setenv("OMP_PLACES", "cores", 1);
  setenv("MPS_OMP_BINDING_SET", "1", 1);
  execv("/proc/self/exe", argv);  // returns only on failure: carry on unbound
}

int main(int argc, char** argv) {
  bind_openmp_threads(argv);
  if (const char* f = std::getenv("MPS_INJECT_FAULT"); f && *f)
    std::fprintf(stderr, "WARNING: MPS_INJECT_FAULT=%s: kernels are deliberately broken (tests only)\n", f);
  if (injected_io_limit() >= 0)
    std::fprintf(stderr, "WARNING: MPS_IO_FAIL_AFTER_BYTES=%lld: writes fail as on a full disk (tests only)\n",
                 injected_io_limit());
  CLI::App app{"mps: explicit MPS (EMPS) benchmark suite"};
  app.require_subcommand(1);
  app.fallthrough();  // options of mps itself may follow the subcommand
  long long max_particles_option = 0;
  app.add_option("--max-particles", max_particles_option,
                 "refuse scenes with more particles than this (default 10000000, or MPS_MAX_PARTICLES)")
      ->check(CLI::PositiveNumber);

  std::string info_scene;
  bool info_json = false;
  auto* info = app.add_subcommand("info", "particle counts, domain, buckets, constants of a scene");
  info->add_option("--scene", info_scene, "scene name (in scenes/) or path")->required();
  info->add_flag("--json", info_json, "print JSON");

  RunArgs run_args;
  auto* run = app.add_subcommand("run", "run a scene and print the timing summary");
  run->add_option("--scene", run_args.scene, "scene name (in scenes/) or path")->required();
  run->add_option("--variant", run_args.variant, "variant (default aos_serial; see mps list)");
  run->add_option("--tuning", run_args.tuning, "OpenMP schedule of the neighbour loops (default: the variant's, see mps list)");
  run->add_option("--threads", run_args.threads, "OpenMP threads (default 1)")->check(kPositive);
  std::string one_isa;  // run, sweep: exported as MPS_ISA, which every solver choice reads
  const char* isa_help = "Highway variants: the target to run (default: the best this CPU runs; see mps list)";
  run->add_option("--isa", one_isa, isa_help);
  run->add_option("--bucket-capacity", run_args.bucket_capacity,
                  "AoSoA slots per bucket to start with (default: from the initial state)")
      ->check(kPositive);
  run->add_option("--steps", run_args.steps, "number of steps (default: the scene's end time)")
      ->check(kPositive);
  run->add_option("--time", run_args.time, "simulated seconds instead of --steps")
      ->check(kPositive);
  auto* output = run->add_option("--output", run_args.output, "directory for ParaView .vtu/.pvd files");
  run->add_option("--every", run_args.every, "output every K steps (default: the scene's interval)")
      ->check(kPositive)
      ->needs(output);
  run->add_option("--json", run_args.json_file, "write the summary as JSON to FILE");
  run->add_flag("--overwrite", run_args.overwrite, "remove an earlier series of this scene from --output first")
      ->needs(output);

  bool quick = false;
  std::string validate_variant = "aos_serial";
  auto* val = app.add_subcommand("validate", "physics validation; exit 1 on any failure");
  val->add_flag("--quick", quick, "fewer experimental points and shorter runs, same bounds");
  val->add_option("--variant", validate_variant, "variant to validate (default aos_serial)");
  int validate_threads = 1;
  val->add_option("--threads", validate_threads, "OpenMP threads (default 1)")->check(kPositive);
  std::vector<std::string> only;
  val->add_option("--only", only, "run only these checks: " + validation_groups())
      ->check(CLI::IsMember(validation_group_list()));

  ListArgs list_args;
  auto* list = app.add_subcommand("list", "kernels, variants, tunings, availability");
  list->add_flag("--json", list_args.json, "print JSON");
  list->add_option("--names", list_args.names, "only the names of the variants this CPU can run: available or simd")
      ->check(CLI::IsMember({"available", "simd"}));
  list->add_flag("--untested", list_args.untested, "one line: what this CPU cannot run, and why");

  CheckArgs check_args;
  auto* check = app.add_subcommand("check", "every variant, tuning and thread count against aos_serial");
  check->add_option("--scene", check_args.scene, "scene (default dambreak_41352)");
  check->add_option("--steps", check_args.steps, "steps from the initial state (default 20)")->check(kPositive);
  check->add_option("--variants", check_args.variants, "variants (default: every available one)")->delimiter(',');
  check->add_option("--tunings", check_args.tunings, "tunings, space separated (default: all)");
  check->add_option("--threads", check_args.threads, "thread counts (default: 1 and all cores)")->delimiter(',')->check(kPositive);
  check->add_option("--bucket-capacity", check_args.bucket_capacity, "AoSoA slots per bucket to start with")->check(kPositive);
  check->add_option("--isa", check_args.isas, "Highway variants: the targets, comma-separated (default: every one this CPU runs)")
      ->delimiter(',');

  BenchConfig bench_cfg;
  std::string bench_threads, summarize_dir;
  auto* bench = app.add_subcommand("bench", "time full simulations for every (variant, tuning, threads)");
  bench->add_option("--scene", bench_cfg.scene, "scene (default dambreak_41352)");
  bench->add_option("--variants", bench_cfg.variants, "variants (default: every available one)")->delimiter(',');
  bench->add_option("--tunings", bench_cfg.tunings, "tunings, space separated, or all (default: each variant's default)");
  bench->add_option("--threads", bench_threads, "comma-separated thread counts or all (default: 1, 2, 4, ... and all cores)");
  bench->add_option("--steps", bench_cfg.steps, "steps per run (default 2000)")->check(kPositive);
  bench->add_option("--isa", bench_cfg.isas,
                    "Highway variants: the targets, comma-separated, each run side by side as variant@TARGET "
                    "(default: the best this CPU runs)")
      ->delimiter(',');
  bench->add_option("--repeat", bench_cfg.repeat, "repeats of each configuration (default 1)")->check(kPositive);
  bench->add_option("--out", bench_cfg.out, "new results directory (default results/<date>-<time>-<host>)");
  bench->add_option("--resume", bench_cfg.resume,
                    "continue this results directory's stored plan (plan.json), skipping records done; "
                    "other arguments, if given, must agree with the plan");
  bench->add_option("--summarize", summarize_dir, "only print the summary of an existing results directory");

  SweepConfig sweep_cfg;
  auto* sweep = app.add_subcommand("sweep", "speed against accuracy: runs varying one setting, with surge-front errors");
  sweep->add_option("--kind", sweep_cfg.kind,
                    "what varies: dt (default; factors of dt until unstable), spacing (factors of l0, dt "
                    "scaled alike), terms (each model option), precision (the variants at the origin and "
                    "--offset away), stability (a dt sweep at each --spacings factor)")
      ->check(CLI::IsMember(sweep_kinds()));
  sweep->add_option("--scene", sweep_cfg.scene, "a dam-break scene (default textbook_19136)");
  sweep->add_option("--variant", sweep_cfg.variant, "variant (default: the fastest fp64 variant this CPU runs)");
  sweep->add_option("--variants", sweep_cfg.variants,
                    "precision: variants, fp64 first (default: every SIMD variant this CPU runs, fp64 first)")
      ->delimiter(',');
  sweep->add_option("--spacings", sweep_cfg.spacings, "stability: factors of l0, increasing (default 1,1.25,2.5)")
      ->delimiter(',')->check(kPositive);
  sweep->add_option("--offset", sweep_cfg.offset,
                    "precision: also run with the tank moved this far along x, y and z, m (default 1000; 0: no)");
  sweep->add_option("--threads", sweep_cfg.threads, "threads (default all cores)")->check(kPositive);
  sweep->add_option("--isa", one_isa, isa_help);
  sweep->add_option("--factors", sweep_cfg.factors,
                    "increasing, the first is the reference: dt factors (default 0.5,1,1.5,2,3,4,6,8,12,16) or, "
                    "for spacing, l0 factors (default 0.5,0.625,1,1.25,2.5)")
      ->delimiter(',')->check(kPositive);
  sweep->add_flag("--until-front", sweep_cfg.until_front,
                  "stop each run at the experiment's last point before the far wall (default: the scene's end)");
  sweep->add_option("--out", sweep_cfg.out, "new results directory (default results/<date>-<time>-<host>-sweep-<kind>)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  if (!one_isa.empty()) setenv("MPS_ISA", one_isa.c_str(), 1);
  if (max_particles_option > 0) set_max_particles(max_particles_option);
  try {
    if (*info) return cmd_info(info_scene, info_json);
    if (*list) return cmd_list(list_args);
    if (*check) return cmd_check(check_args);
    if (*sweep) {
      sweep_cfg.progress = progress_wanted();
      sweep_cfg.stop = &g_stop;
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
      return run_sweep(sweep_cfg);
    }
    if (*bench) {
      if (!summarize_dir.empty()) {
        if (!std::filesystem::exists(std::filesystem::path(summarize_dir) / "runs.jsonl"))
          throw BadInput("--summarize " + summarize_dir + ": no runs.jsonl there");
        summarize_results(summarize_dir, true);
        return kOk;
      }
      if (!bench_threads.empty() && bench_threads != "all") {
        std::stringstream ss(bench_threads);
        std::string item;
        while (std::getline(ss, item, ',')) {
          int n = 0;
          try {
            n = std::stoi(item);
          } catch (const std::exception&) {
          }
          if (n < 1) throw BadInput("--threads: '" + item + "' is not a positive thread count");
          bench_cfg.threads.push_back(n);
        }
      }
      if (!bench_cfg.out.empty() && !bench_cfg.resume.empty()) throw BadInput("give --out or --resume, not both");
      for (const char* key : {"scene", "variants", "tunings", "threads", "isa", "steps", "repeat"})
        if (bench->get_option(std::string("--") + key)->count() > 0) bench_cfg.given.insert(key);
      bench_cfg.progress = progress_wanted();
      bench_cfg.stop = &g_stop;
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
      return run_bench(bench_cfg);
    }
    if (*run) return cmd_run(run_args);
    if (*val) return cmd_validate(quick, validate_variant, validate_threads, only);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const IoError& e) {  // a write failed mid-run: what was written before is intact
    std::fprintf(stderr, "error: %s\n", e.what());
    return kIoFailure;
  } catch (const std::filesystem::filesystem_error& e) {  // e.g. an unwritable --output
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: out of memory: the scene or run needs more than this machine gives "
                         "(a smaller scene, or fewer particles via --max-particles, is refused before allocating)\n");
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kFailedCheck;
  }
  return kOk;
}
