// The full-run benchmark driver: plan, estimate, progress, records, resume, summary.
#include "harness/bench.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "harness/choice.hpp"
#include "harness/context.hpp"
#include "harness/cost_model.hpp"
#include "harness/simulation.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"

namespace mps {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string hex(std::uint64_t v) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::string record_key(const std::string& scene, const std::string& variant, const std::string& tuning,
                       int threads, long steps, int repeat) {
  return scene + "|" + variant + "|" + tuning + "|" + std::to_string(threads) + "|" +
         std::to_string(steps) + "|" + std::to_string(repeat);
}

std::vector<json> read_records(const fs::path& file) {
  std::vector<json> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      out.push_back(json::parse(line));
    } catch (const json::parse_error&) {
      // A line cut short by a kill mid-write is not a record; resume redoes it.
    }
  }
  return out;
}


double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? NAN : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct PlanItem {
  SolverChoice choice;
  int repeat;
};

}  // namespace

std::vector<int> default_thread_list(int cores) {
  std::vector<int> t;
  for (int n = 1; n < cores; n *= 2) t.push_back(n);
  t.push_back(std::max(cores, 1));
  return t;
}

json summarize_results(const fs::path& dir, bool print) {
  const std::vector<json> records = read_records(dir / "runs.jsonl");
  struct Group {
    std::string variant, tuning, scene;
    int threads;
    std::vector<double> seconds;
    int unstable = 0, errors = 0;
  };
  std::map<std::tuple<std::string, std::string, std::string, int>, Group> groups;
  for (const json& r : records) {
    auto key = std::make_tuple(r.value("scene", ""), r.value("variant", ""), r.value("tuning", ""),
                               r.value("threads", 0));
    Group& g = groups[key];
    g.scene = std::get<0>(key), g.variant = std::get<1>(key), g.tuning = std::get<2>(key);
    g.threads = std::get<3>(key);
    const std::string status = r.value("status", "");
    if (status == "ok")
      g.seconds.push_back(r.at("wall_seconds").get<double>());
    else if (status == "unstable")
      ++g.unstable;
    else
      ++g.errors;
  }
  json out = json::array();
  std::map<std::tuple<std::string, std::string, std::string>, double> one_thread;
  double serial = NAN;
  for (auto& [key, g] : groups) {
    const double m = median(g.seconds);
    if (g.threads == 1) one_thread[{g.scene, g.variant, g.tuning}] = m;
    if (g.variant == "aos_serial") serial = m;
  }
  std::vector<std::string> warnings;
  for (auto& [key, g] : groups) {
    json row = {{"scene", g.scene}, {"variant", g.variant}, {"tuning", g.tuning},
                {"threads", g.threads}, {"runs", g.seconds.size()}, {"unstable", g.unstable},
                {"errors", g.errors}};
    if (!g.seconds.empty()) {
      const double m = median(g.seconds), lo = *std::min_element(g.seconds.begin(), g.seconds.end());
      double mean = 0, var = 0;
      for (double s : g.seconds) mean += s / g.seconds.size();
      for (double s : g.seconds) var += (s - mean) * (s - mean) / std::max<std::size_t>(g.seconds.size() - 1, 1);
      const double cv = g.seconds.size() > 1 ? std::sqrt(var) / mean : 0.0;
      row["median_seconds"] = m;
      row["min_seconds"] = lo;
      row["cv"] = cv;
      if (std::isfinite(serial)) row["speedup_vs_aos_serial"] = serial / m;
      const auto base = one_thread.find({g.scene, g.variant, g.tuning});
      if (base != one_thread.end() && std::isfinite(base->second)) row["speedup_vs_1_thread"] = base->second / m;
      if (cv > 0.05)
        warnings.push_back(g.variant + "/" + g.tuning + "/threads:" + std::to_string(g.threads) +
                           ": CV " + std::to_string(100 * cv).substr(0, 4) +
                           " % over " + std::to_string(g.seconds.size()) + " repeats is above 5 %: noisy, quote with care");
    }
    out.push_back(row);
  }
  if (print) {
    std::printf("\n%-34s %5s %10s %10s %6s %11s %11s\n", "variant/tuning/threads", "runs",
                "median s", "min s", "CV", "vs serial", "vs 1 thread");
    for (const json& r : out) {
      const std::string label = r["variant"].get<std::string>() + "/" + r["tuning"].get<std::string>() +
                                "/threads:" + std::to_string(r["threads"].get<int>());
      if (!r.contains("median_seconds")) {
        std::printf("%-34s %5d   (%d unstable, %d errors)\n", label.c_str(), 0, r["unstable"].get<int>(),
                    r["errors"].get<int>());
        continue;
      }
      auto ratio = [&r](const char* k) {
        char b[32];
        if (r.contains(k)) std::snprintf(b, sizeof b, "%10.2fx", r[k].get<double>());
        else std::snprintf(b, sizeof b, "%11s", "-");
        return std::string(b);
      };
      std::printf("%-34s %5zu %10.3f %10.3f %5.1f%% %s %s\n", label.c_str(),
                  r["runs"].get<std::size_t>(), r["median_seconds"].get<double>(),
                  r["min_seconds"].get<double>(), 100 * r["cv"].get<double>(),
                  ratio("speedup_vs_aos_serial").c_str(), ratio("speedup_vs_1_thread").c_str());
    }
    for (const auto& w : warnings) std::printf("WARNING: %s\n", w.c_str());
  }
  return {{"rows", out}, {"warnings", warnings}};
}

fs::path default_results_dir(const std::string& suffix) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  return fs::path(MPS_SOURCE_DIR) / "results" / (std::string(stamp) + "-" + host + suffix);
}

json measure_run(const MeasureRequest& q, bool& interrupted) {
  interrupted = false;
  const Params& params = *q.params;
  const ParticleSet& initial = *q.initial;
  json rec = {{"schema", 1},
              {"scene", q.scene},
              {"particles", initial.size()},
              {"variant", q.choice.variant_name()},
              {"target", q.choice.target()},
              {"tuning", q.choice.tuning.name()},
              {"precision", q.choice.variant->info.precision},
              {"threads", q.choice.threads},
              {"steps", q.steps},
              {"repeat", q.repeat}};
  try {
    auto solver = q.choice.variant->make(params, q.choice.options());
    solver->load(initial);
    RunSettings warm;
    warm.steps = 1;
    warm.stop = q.stop;
    if (q.observe) warm.after_step = q.observe;
    const RunResult w = run_simulation(*solver, params, warm);
    // Work counts sampled on the state every 100 steps (untimed), averaged.
    std::array<double, kKernelCount> pairs{}, cands{};
    int samples = 0;
    auto sample = [&](Solver& s) {
      const auto counts = count_work(s.canonical(), params);
      for (std::size_t k = 0; k < kKernelCount; ++k) pairs[k] += counts[k].pairs, cands[k] += counts[k].candidates;
      ++samples;
    };
    sample(*solver);
    RunSettings measured;
    measured.steps = q.steps - 1;
    measured.progress = q.progress;
    measured.stop = q.stop;
    measured.after_step = [&](long step, double time, Solver& s) {
      if (step % 100 == 0) sample(s);
      if (q.observe) q.observe(step + 1, time + params.dt, s);  // steps and time of the whole run
    };
    const RunResult r = q.steps > 1 && !w.instability ? run_simulation(*solver, params, measured) : RunResult{};
    if ((q.stop && q.stop->load()) || w.interrupted || r.interrupted) {
      interrupted = true;
      return rec;
    }
    const long measured_steps = q.steps - 1;
    double pairs_per_step = 0, cands_per_step = 0;
    json kernel_seconds, kernel_pairs;
    for (const auto& k : kKernels) {
      const std::size_t i = index(k.id);
      kernel_seconds[std::string(k.name)] = r.kernels.seconds[i];
      const double calls_per_step = measured_steps > 0 ? static_cast<double>(r.kernels.calls[i]) / measured_steps : 0;
      kernel_pairs[std::string(k.name)] = samples ? pairs[i] / samples * calls_per_step : 0;
      pairs_per_step += samples ? pairs[i] / samples * calls_per_step : 0;
      cands_per_step += samples ? cands[i] / samples * calls_per_step : 0;
    }
    const bool unstable = w.instability || r.instability;
    rec["status"] = unstable ? "unstable" : "ok";
    if (unstable) {
      const Instability& bad = w.instability ? *w.instability : *r.instability;
      const long step = w.instability ? w.unstable_step : r.unstable_step + 1;
      rec["unstable_step"] = step;
      rec["message"] = "step " + std::to_string(step) + ": particle " + std::to_string(bad.particle) + ": " + bad.reason;
    }
    rec["warmup_seconds"] = w.wall_seconds;
    rec["measured_steps"] = measured_steps;
    rec["wall_seconds"] = r.wall_seconds;
    rec["kernel_seconds"] = kernel_seconds;
    rec["in_range_pairs_per_step"] = kernel_pairs;
    rec["particle_steps_per_second"] = r.wall_seconds > 0 ? initial.size() * r.steps_done / r.wall_seconds : 0.0;
    rec["pairs_per_second"] = r.wall_seconds > 0 ? pairs_per_step * r.steps_done / r.wall_seconds : 0.0;
    rec["candidates_per_second"] = r.wall_seconds > 0 ? cands_per_step * r.steps_done / r.wall_seconds : 0.0;
    rec["ghosts"] = w.instability ? w.ghosts : r.ghosts;
    rec["checksum"] = hex(w.instability ? w.checksum : r.checksum);
    json counters = json::object();
    for (const auto& [name, value] : solver->counters()) counters[name] = value;
    rec["counters"] = counters;
    std::printf("%.2f s (+%.3f s warm-up)%s\n", r.wall_seconds, w.wall_seconds, unstable ? " UNSTABLE" : "");
  } catch (const std::exception& e) {
    rec["status"] = "error";
    rec["message"] = e.what();
    std::printf("error: %s\n", e.what());
  }
  return rec;
}

int run_bench(const BenchConfig& cfg) {
  const bool resuming = !cfg.resume.empty();
  const fs::path dir = resuming ? cfg.resume : (cfg.out.empty() ? default_results_dir() : cfg.out);
  if (resuming && !fs::exists(dir / "runs.jsonl"))
    throw BadInput("--resume " + dir.string() + ": no runs.jsonl there");
  if (!resuming && fs::exists(dir))
    throw BadInput("output directory " + dir.string() + " exists; results are never overwritten "
                   "(use --resume to continue it)");

  const Scene scene = load_scene(cfg.scene, fs::path(MPS_SOURCE_DIR) / "scenes");
  const Params params = make_params(scene);
  const ParticleSet initial = generate_particles(scene);
  const int cores = physical_cores();
  const std::vector<int> threads = cfg.threads.empty() ? default_thread_list(cores) : cfg.threads;

  // The plan: repeats x (variants x tunings x threads), round-robin, so a busy spell on this
  // shared machine slows one repeat of every configuration rather than all of one.
  std::vector<SolverChoice> configurations;
  std::vector<PlanItem> plan;
  for (const auto& v : variants()) {
    const std::string name(v.info.name);
    if (!cfg.variants.empty() && std::find(cfg.variants.begin(), cfg.variants.end(), name) == cfg.variants.end()) continue;
    if (Availability a = v.availability(); !a.available) {
      if (!cfg.variants.empty()) throw BadInput("variant '" + name + "' cannot run on this machine: " + a.reason);
      std::printf("skipping %s: %s\n", name.c_str(), a.reason.c_str());
      continue;
    }
    std::vector<std::string> tunings;
    if (!v.info.tunable) tunings = {kSerialTuning.name()};
    else if (cfg.tunings.empty()) tunings = {default_tuning_of(v.info).name()};
    else if (cfg.tunings.size() == 1 && cfg.tunings[0] == "all")
      for (const Tuning& t : tunings_of(v)) tunings.push_back(t.name());
    else {
      const auto taken = tunings_of(v);
      for (const auto& t : cfg.tunings) {
        // A tuning only some variants implement (affinity) is skipped where absent; an unknown
        // name still fails below.
        const auto parsed = tuning_from_name(t);
        if (parsed && std::find(taken.begin(), taken.end(), *parsed) == taken.end()) {
          std::printf("skipping %s/%s: %s does not implement it\n", name.c_str(), t.c_str(), name.c_str());
          continue;
        }
        tunings.push_back(t);
      }
    }
    for (const auto& t : tunings)
      for (int n : threads) {
        if (!v.info.tunable && n != 1) continue;
        for (const std::string& isa : targets_to_run(v, cfg.isas, false))
          configurations.push_back(resolve_choice(name, t, n, isa));
      }
  }
  for (int r = 0; r < cfg.repeat; ++r)
    for (const SolverChoice& c : configurations) plan.push_back({c, r});
  for (const auto& name : cfg.variants) resolve_choice(name, "", 1);  // unknown: exit 2
  if (plan.empty()) throw BadInput("nothing to run: no available variant matches");

  std::set<std::string> done;
  if (resuming)
    for (const json& r : read_records(dir / "runs.jsonl"))
      done.insert(record_key(r.value("scene", ""), r.value("variant", ""), r.value("tuning", ""),
                             r.value("threads", 0), r.value("steps", 0L), r.value("repeat", 0)));
  fs::create_directories(dir);
  if (!resuming) {
    std::ofstream(dir / "context.json") << machine_context(threads).dump(2) << "\n";
  } else {
    json ctx = json::parse(std::ifstream(dir / "context.json"), nullptr, false);
    if (ctx.is_discarded()) ctx = json::object();
    const json now = machine_context({});
    if (ctx["git"] != now["git"] || ctx["build"] != now["build"])
      std::printf("WARNING: resuming with a different build or commit than the directory's context\n");
    ctx["resumed"].push_back(now["date"]);
    std::ofstream(dir / "context.json") << ctx.dump(2) << "\n";
  }

  // Estimate from a two-step calibration of each configuration; the developing surge makes
  // later steps dearer (about 1.6x the first ones on the dam breaks).
  std::map<std::string, double> per_step;
  double estimate = 0;
  int todo = 0;
  for (const PlanItem& it : plan) {
    if (done.count(record_key(scene.name, it.choice.variant_name(), it.choice.tuning.name(),
                              it.choice.threads, cfg.steps, it.repeat)))
      continue;
    ++todo;
    const std::string label = it.choice.label();
    if (!per_step.count(label)) {
      auto solver = it.choice.variant->make(params, it.choice.options());
      solver->load(initial);
      RunSettings two;
      two.steps = 1;
      run_simulation(*solver, params, two);
      per_step[label] = run_simulation(*solver, params, two).wall_seconds;
    }
    estimate += 1.6 * per_step[label] * cfg.steps;
  }
  std::printf("mps bench: %s (%zu particles), %ld steps, %zu runs planned, %d to do -> %s\n",
              scene.name.c_str(), initial.size(), cfg.steps, plan.size(), todo, dir.string().c_str());
  std::printf("estimate: %.1f minutes (2-step calibration x 1.6 for the developing flow)\n", estimate / 60);
  std::fflush(stdout);

  std::ofstream records(dir / "runs.jsonl", std::ios::app);
  int index_in_plan = 0;
  for (const PlanItem& it : plan) {
    ++index_in_plan;
    const std::string variant = it.choice.variant_name(), tuning = it.choice.tuning.name();
    const std::string key = record_key(scene.name, variant, tuning, it.choice.threads, cfg.steps, it.repeat);
    if (done.count(key)) continue;
    std::printf("[%d/%zu] %s repeat %d ... ", index_in_plan, plan.size(), it.choice.label().c_str(), it.repeat);
    std::fflush(stdout);
    bool interrupted = false;
    const json rec = measure_run({scene.name, &params, &initial, it.choice, cfg.steps, it.repeat, cfg.progress,
                                  cfg.stop, {}},
                                 interrupted);
    if (interrupted) {
      std::printf("interrupted: record discarded\n");
      return 130;
    }
    records << rec.dump() << "\n";
    records.flush();
  }
  summarize_results(dir, true);
  std::printf("results in %s\n", dir.string().c_str());
  return 0;
}

}  // namespace mps
