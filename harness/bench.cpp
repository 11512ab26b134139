// The full-run benchmark driver: plan, estimate, progress, records, resume, summary.
#include "harness/bench.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include "harness/choice.hpp"
#include "harness/context.hpp"
#include "harness/cost_model.hpp"
#include "harness/plan.hpp"
#include "harness/run_record.hpp"
#include "harness/safe_io.hpp"
#include "harness/scene_info.hpp"
#include "harness/simulation.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"
#include "variants/common/mpi_world.hpp"

namespace mps {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string record_key(const std::string& scene, const std::string& variant,
                       const std::string& tuning, int threads, long steps, int repeat, int ranks) {
  return scene + "|" + variant + "|" + tuning + "|" + std::to_string(threads) + "|" +
         std::to_string(steps) + "|" + std::to_string(repeat) + "|" + std::to_string(ranks);
}

bool hybrid(const VariantEntry& v) {
  return std::string_view(v.info.parallelism).find("MPI") != std::string_view::npos;
}

// A record is a line holding a JSON object with the keys that identify its run.
bool is_record(const json& j) {
  if (!j.is_object()) return false;
  for (const char* k : {"scene", "variant", "tuning", "status"})
    if (!j.contains(k) || !j[k].is_string()) return false;
  for (const char* k : {"threads", "steps", "repeat"})
    if (!j.contains(k) || !j[k].is_number_integer()) return false;
  return true;
}

struct RecordFile {
  std::vector<json> records;
  std::vector<std::string> good_lines;                // verbatim
  std::vector<std::pair<long, std::string>> damaged;  // line number, text
  bool ends_cut = false;                              // no newline after the last line
};

RecordFile read_record_file(const fs::path& file) {
  RecordFile out;
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  out.ends_cut = !text.empty() && text.back() != '\n';
  std::size_t at = 0;
  long number = 0;
  while (at < text.size()) {
    std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(at, nl - at);
    at = nl + 1;
    ++number;
    if (line.empty()) continue;
    json j = json::parse(line, nullptr, false);
    // The last line without its newline was cut short by a kill or a full disk, even if it
    // happens to parse: it is set aside with the junk.
    const bool cut = out.ends_cut && at > text.size();
    if (!j.is_discarded() && is_record(j) && !cut) {
      out.records.push_back(std::move(j));
      out.good_lines.push_back(line);
    } else {
      out.damaged.emplace_back(number, line);
    }
  }
  return out;
}

std::vector<json> read_records(const fs::path& file) {
  return read_record_file(file).records;
}

std::string utc_stamp() {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", std::gmtime(&now));
  return stamp;
}

// Damaged lines of runs.jsonl go to runs.damaged-<stamp>.jsonl (kept, named), and runs.jsonl
// keeps the whole records, so appending starts on a line of its own.
void set_damaged_lines_aside(const fs::path& dir) {
  const fs::path runs = dir / "runs.jsonl";
  if (!fs::exists(runs)) return;
  const RecordFile f = read_record_file(runs);
  if (f.damaged.empty()) return;
  const fs::path aside = dir / ("runs.damaged-" + utc_stamp() + ".jsonl");
  std::string bad, numbers, good;
  for (const auto& [n, line] : f.damaged)
    bad += line + "\n", numbers += (numbers.empty() ? "" : ", ") + std::to_string(n);
  for (const auto& line : f.good_lines) good += line + "\n";
  replace_file(aside, bad);
  replace_file(runs, good);
  std::printf(
      "runs.jsonl: line%s %s %s not a whole record (cut short or damaged): moved to %s; "
      "%zu records kept\n",
      f.damaged.size() > 1 ? "s" : "", numbers.c_str(), f.damaged.size() > 1 ? "were" : "was",
      aside.filename().c_str(), f.records.size());
}

// A file-safe name for a configuration (labels hold '/', ',' and ':').
std::string file_safe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.' && c != '@') c = '_';
  return s;
}

// FNV-1a of the running binary: the same bits, or not.
std::string binary_hash() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i)
      h = (h ^ static_cast<unsigned char>(buf[i])) * 1099511628211ull;
    if (!in) break;
  }
  return hex_checksum(h);
}

// One run of a hybrid variant on `ranks` ranks as its own job: mpirun starts this binary's
// mps bench for that one run into dir/mpi/NAME, and its record comes back with the repeat
// number and the launch line. Each rank gets threads cores where the machine has them (Open
// MPI's slot:PE mapping); oversubscribed, nothing is bound (the record says so) and OpenMP's
// threads sleep at barriers instead of spinning on cores another rank's threads need.
json spawn_mpi_run(const fs::path& dir, const std::string& scene, const SolverChoice& c, long steps,
                   int ranks, int repeat, bool& interrupted) {
  const std::string name =
      file_safe(c.label() + "_ranks" + std::to_string(ranks) + "_repeat" + std::to_string(repeat));
  const fs::path out = dir / "mpi" / name, log = dir / "mpi" / (name + ".log");
  std::error_code ec;
  fs::create_directories(dir / "mpi");
  fs::remove_all(out, ec);  // a run a kill cut short left it unfinished
  const bool fits = ranks * c.threads <= physical_cores();
  std::vector<std::string> argv = {"mpirun", "--oversubscribe", "-np", std::to_string(ranks)};
  if (::geteuid() == 0) argv.push_back("--allow-run-as-root");
  for (const std::string& a :
       fits ? std::vector<std::string>{"--map-by", "slot:PE=" + std::to_string(c.threads),
                                       "--bind-to", "core", "-x", "OMP_PROC_BIND=close"}
            : std::vector<std::string>{"--bind-to", "none", "-x", "OMP_PROC_BIND=false", "-x",
                                       "OMP_WAIT_POLICY=passive"})
    argv.push_back(a);
  for (const char* e : {"OMP_PLACES=cores", "MPS_OMP_BINDING_SET=1", "MPS_NO_PROGRESS=1"})
    argv.insert(argv.end(), {"-x", e});
  if (const char* b = std::getenv("MPS_MPI_BALANCE"))
    argv.insert(argv.end(), {"-x", std::string("MPS_MPI_BALANCE=") + b});
  argv.insert(argv.end(), {fs::read_symlink("/proc/self/exe").string(), "bench", "--scene", scene,
                           "--variants", c.variant_name(), "--tunings", c.tuning.name(),
                           "--threads", std::to_string(c.threads), "--steps", std::to_string(steps),
                           "--repeat", "1", "--out", out.string()});
  if (!c.isa.empty()) argv.insert(argv.end(), {"--isa", c.isa});
  std::string line;
  for (const std::string& a : argv) line += (line.empty() ? "" : " ") + a;

  const pid_t child = fork();
  if (child == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2);
    std::vector<char*> args;
    for (std::string& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    std::fprintf(stderr, "cannot run mpirun: %s\n", std::strerror(errno));
    ::_exit(127);
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) < 0) status = -1;
  const int code = status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 130 || (status >= 0 && WIFSIGNALED(status) && WTERMSIG(status) == SIGINT)) {
    interrupted = true;
    return {};
  }
  std::vector<json> got = code == 0 ? read_records(out / "runs.jsonl") : std::vector<json>{};
  json rec;
  if (got.size() == 1) {
    rec = got.front();
  } else {
    rec = {{"schema", 1},
           {"scene", scene},
           {"variant", c.variant_name()},
           {"target", c.target()},
           {"tuning", c.tuning.name()},
           {"precision", c.variant->info.precision},
           {"threads", c.threads},
           {"ranks", ranks},
           {"steps", steps},
           {"status", "error"},
           {"message", "mpirun exited " + std::to_string(code) + " (" + std::to_string(got.size()) +
                           " records): see " + fs::relative(log, dir).string()}};
  }
  rec["repeat"] = repeat;
  rec["launch"] = line;
  rec["bound"] = fits;
  rec["mpi_results"] = fs::relative(out, dir).string();
  if (rec.value("status", "") == "ok")
    std::printf("%.2f s (+%.3f s warm-up)\n", rec.value("wall_seconds", 0.0),
                rec.value("warmup_seconds", 0.0));
  else
    std::printf("%s\n", rec.value("message", std::string("error")).c_str());
  return rec;
}

}  // namespace

std::vector<int> default_thread_list(int cores) {
  std::vector<int> t;
  for (int n = 1; n < cores; n *= 2) t.push_back(n);
  t.push_back(std::max(cores, 1));
  return t;
}

int print_summary(const fs::path& dir) {
  const fs::path source(MPS_SOURCE_DIR);
  const char* chosen =
      std::getenv("MPS_PYTHON");  // another interpreter with the analysis's packages
  const fs::path python =
      chosen && *chosen ? fs::path(chosen) : source / ".venv" / "bin" / "python";
  const std::string absolute = fs::absolute(dir).string();
  if (!fs::exists(python)) {
    std::printf(
        "summary (medians, min, CV, speed-ups): no %s; cd %s && make venv && .venv/bin/python -m "
        "analysis summary %s\n",
        python.c_str(), source.c_str(), absolute.c_str());
    return -1;
  }
  std::printf("\n");
  std::fflush(stdout);
  const pid_t child = fork();
  if (child < 0) throw IoError(std::string("cannot start the analysis: ") + std::strerror(errno));
  if (child == 0) {
    if (chdir(source.c_str()) == 0)
      execl(python.c_str(), python.c_str(), "-m", "analysis", "summary", absolute.c_str(),
            static_cast<char*>(nullptr));
    std::fprintf(stderr, "cannot run %s: %s\n", python.c_str(), std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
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
  if (q.steps < 2)
    throw BadInput("a measured run needs at least 2 steps (the first is the warm-up)");
  const Params& params = *q.params;
  const ParticleSet& initial = *q.initial;
  RunRecordInput identity{q.scene, initial.size(), &q.choice, q.steps, "error", {}, {}, 0, {}};
  try {
    auto solver = q.choice.variant->make(params, q.choice.options());
    solver->load(initial);
    RunSettings warm;
    warm.steps = 1;
    warm.stop = q.stop;
    warm.unstable_dir = q.unstable_dir;
    warm.output_stem = q.unstable_stem;
    if (q.observe) warm.after_step = q.observe;
    const RunResult w = run_simulation(*solver, params, warm);
    // Work counts sampled on the state every 100 steps (untimed), averaged.
    std::array<double, kKernelCount> pairs{}, cands{};
    int samples = 0;
    auto sample = [&](Solver& s) {
      const auto counts = count_work(s.canonical(), params);
      for (std::size_t k = 0; k < kKernelCount; ++k)
        pairs[k] += counts[k].pairs, cands[k] += counts[k].candidates;
      ++samples;
    };
    sample(*solver);
    RunSettings measured;
    measured.steps = q.steps - 1;
    measured.progress = q.progress;
    measured.stop = q.stop;
    measured.unstable_dir = q.unstable_dir;
    measured.output_stem = q.unstable_stem;
    measured.after_step = [&](long step, double time, Solver& s) {
      if (step % 100 == 0) sample(s);
      if (q.observe) q.observe(step + 1, time + params.dt, s);  // steps and time of the whole run
    };
    const RunResult r =
        q.steps > 1 && !w.instability ? run_simulation(*solver, params, measured) : RunResult{};
    if ((q.stop && q.stop->load()) || w.interrupted || r.interrupted) {
      interrupted = true;
      return run_record(identity);
    }
    const long measured_steps = q.steps - 1;
    double pairs_per_step = 0, cands_per_step = 0;
    json kernel_pairs;
    for (const auto& k : kKernels) {
      const std::size_t i = index(k.id);
      const double calls_per_step =
          measured_steps > 0 ? static_cast<double>(r.kernels.calls[i]) / measured_steps : 0;
      kernel_pairs[std::string(k.name)] = samples ? pairs[i] / samples * calls_per_step : 0;
      pairs_per_step += samples ? pairs[i] / samples * calls_per_step : 0;
      cands_per_step += samples ? cands[i] / samples * calls_per_step : 0;
    }
    const bool unstable = w.instability || r.instability;
    RunRecordInput in = identity;
    in.status = unstable ? "unstable" : "ok";
    in.timed = &r;
    in.final_state = w.instability ? &w : &r;
    in.unstable_step = w.instability ? w.unstable_step : r.unstable_step + 1;
    in.counters = solver->counters();
    json rec = run_record(in);
    rec["repeat"] = q.repeat;
    rec["warmup_seconds"] = w.wall_seconds;
    rec["measured_steps"] = measured_steps;
    rec["in_range_pairs_per_step"] = kernel_pairs;
    const double per_second = r.wall_seconds > 0 ? r.steps_done / r.wall_seconds : 0.0;
    rec["pairs_per_second"] = pairs_per_step * per_second;
    rec["candidates_per_second"] = cands_per_step * per_second;
    std::printf("%.2f s (+%.3f s warm-up)%s\n", r.wall_seconds, w.wall_seconds,
                unstable ? " UNSTABLE" : "");
    return rec;
  } catch (const std::exception& e) {
    json rec = run_record(identity);
    rec["repeat"] = q.repeat;
    rec["message"] = e.what();
    std::printf("error: %s\n", e.what());
    return rec;
  }
}

namespace {

json request_json(const BenchConfig& c) {
  return {{"scene", c.scene},     {"variants", c.variants}, {"tunings", c.tunings},
          {"threads", c.threads}, {"isa", c.isas},          {"ranks", c.ranks},
          {"steps", c.steps},     {"repeat", c.repeat}};
}

json binary_json() {
  json b = git_json();
  b["build"] = build_json();
  b["hash"] = binary_hash();
  return b;
}

json parse_json_file(const fs::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw BadInput(file.string() + ": cannot be read (" + what + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  json j = json::parse(ss.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw BadInput(file.string() +
                   " is damaged (not a JSON object): refused and left as it is; restore it, "
                   "or start a new directory with --out");
  return j;
}

// What of the plan's binary this one contradicts: another commit or build; the same commit
// from a tree with edits counts only when the bits differ.
std::vector<std::string> binary_differences(const json& stored, const json& now) {
  std::vector<std::string> out;
  if (stored.value("commit", "") != now.value("commit", ""))
    out.push_back("commit " + stored.value("commit", "?") + " in the plan, " +
                  now.value("commit", "?") + " here");
  if (stored.value("build", json()) != now.value("build", json()))
    out.push_back("build " + stored.value("build", json()).dump() + " in the plan, " +
                  now.value("build", json()).dump() + " here");
  if ((stored.value("dirty", false) || now.value("dirty", false)) &&
      stored.value("hash", "") != now.value("hash", ""))
    out.push_back("binary (a tree with uncommitted edits) " + stored.value("hash", "?") +
                  " in the plan, " + now.value("hash", "?") + " here");
  return out;
}

// One mps bench writes a directory at a time: a second is refused rather than interleaved.
class DirectoryLock {
 public:
  DirectoryLock() = default;
  explicit DirectoryLock(const fs::path& dir) {
    const fs::path file = dir / ".lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw IoError("cannot open " + file.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw BadInput(dir.string() + ": another mps bench is writing this directory");
  }
  DirectoryLock(DirectoryLock&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  DirectoryLock& operator=(DirectoryLock&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }
  ~DirectoryLock() {
    if (fd_ >= 0) ::close(fd_);
  }

 private:
  int fd_ = -1;
};

std::string joined(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : sep) + i;
  return out;
}

}  // namespace

int run_bench(const BenchConfig& asked) {
  BenchConfig cfg = asked;
  const bool resuming = !cfg.resume.empty();
  // The ranks of an MPI job take rank 0's directory (a default name holds the time).
  const bool writer = mpi::rank() == 0;
  const fs::path dir = mpi::broadcast(
      (resuming ? cfg.resume : (cfg.out.empty() ? default_results_dir() : cfg.out)).string(), 0);
  json stored;
  if (resuming) {
    if (!fs::is_directory(dir))
      throw BadInput("--resume " + dir.string() + ": no such results directory");
    if (!fs::exists(dir / "plan.json"))
      throw BadInput("--resume " + dir.string() +
                     ": no plan.json there (not made by mps bench, or made before "
                     "plans were stored), so what it was meant to hold is unknown; start a new "
                     "directory with --out");
    stored = parse_json_file(dir / "plan.json", "the plan");
    if (!stored.contains("request") || !stored["request"].is_object())
      throw BadInput((dir / "plan.json").string() +
                     " is damaged (no request): refused and left as it is");
    // Arguments given with --resume must be the plan's; the plan supplies the rest.
    const json given = request_json(cfg);
    std::vector<std::string> differ;
    for (const auto& key : cfg.given)
      if (given[key] != stored["request"].value(key, json()))
        differ.push_back("--" + key + " " + given[key].dump() + " (the plan has " +
                         stored["request"][key].dump() + ")");
    if (!differ.empty())
      throw BadInput("--resume " + dir.string() + ": " + joined(differ, "; ") +
                     ": contradicts the directory's plan; give --resume DIR alone to continue it, "
                     "or --out NEW "
                     "for another plan");
    try {
      const json& q = stored["request"];
      cfg.scene = q.at("scene").get<std::string>();
      cfg.variants = q.at("variants").get<std::vector<std::string>>();
      cfg.tunings = q.at("tunings").get<std::vector<std::string>>();
      cfg.threads = q.at("threads").get<std::vector<int>>();
      cfg.isas = q.at("isa").get<std::vector<std::string>>();
      cfg.ranks = q.value("ranks", std::vector<int>{});
      cfg.steps = q.at("steps").get<long>();
      cfg.repeat = q.at("repeat").get<int>();
    } catch (const json::exception& e) {
      throw BadInput((dir / "plan.json").string() + " is damaged (" + e.what() +
                     "): refused and left as it is");
    }
  } else if (fs::exists(dir)) {
    throw BadInput("output directory " + dir.string() +
                   " exists; results are never overwritten "
                   "(use --resume to continue it)");
  }
  if (cfg.steps < 2)
    throw BadInput("--steps " + std::to_string(cfg.steps) +
                   ": at least 2 (the first step is a warm-up timed "
                   "apart, so one step measures nothing)");

  const Scene scene = load_scene(cfg.scene, fs::path(MPS_SOURCE_DIR) / "scenes");
  const Params params = make_params(scene);
  const ParticleSet initial = generate_particles(scene);
  const int cores = physical_cores();
  const std::vector<int> threads = cfg.threads.empty() ? default_thread_list(cores) : cfg.threads;

  // --ranks: each hybrid variant's runs become mpirun jobs, one per rank count; with no
  // variants named, the hybrid ones run.
  std::vector<std::string> variant_names = cfg.variants;
  if (!cfg.ranks.empty()) {
    if (mpi::size() > 1)
      throw BadInput("--ranks starts an mpirun job for each run: give it without mpirun");
    if (variant_names.empty())
      for (const VariantEntry& v : variants())
        if (hybrid(v)) variant_names.emplace_back(v.info.name);
  }
  const PlanRequest plan_request{variant_names, cfg.tunings, threads,   cfg.isas,
                                 false,         false,       cfg.repeat};
  const Plan planned = make_plan(plan_request);
  for (const auto& [name, why] : planned.unavailable)
    std::printf("skipping %s: %s\n", name.c_str(), why.c_str());
  for (const std::string& skipped : planned.not_implemented)
    std::printf("skipping %s: %s does not implement it\n", skipped.c_str(),
                skipped.substr(0, skipped.find('/')).c_str());
  const std::vector<SolverChoice>& configurations = planned.configurations;
  // The runs, round-robin over repeats: a hybrid variant's once for each --ranks count.
  struct Job {
    SolverChoice choice;
    int repeat, ranks;
    bool spawned;  // an mpirun job of its own
  };
  std::vector<Job> plan;
  for (const PlannedRun& it : planned.runs) {
    if (hybrid(*it.choice.variant) && !cfg.ranks.empty())
      for (int r : cfg.ranks) plan.push_back({it.choice, it.repeat, r, true});
    else
      plan.push_back({it.choice, it.repeat, mpi::size(), false});
  }
  if (plan.empty()) throw BadInput("nothing to run: no available variant matches");

  json labels = json::array();
  for (const SolverChoice& c : configurations) labels.push_back(c.label());
  const json plan_json = {{"schema", 1},
                          {"request", request_json(cfg)},
                          {"configurations", labels},
                          {"records", plan.size()},
                          {"ranks", cfg.ranks},
                          {"scene",
                           {{"name", scene.name},
                            {"particles", initial.size()},
                            {"initial_checksum", hex_checksum(checksum(initial))}}},
                          {"binary", binary_json()}};
  if (resuming) {
    std::vector<std::string> differ =
        binary_differences(stored.value("binary", json::object()), plan_json["binary"]);
    if (stored.value("scene", json::object()) != plan_json["scene"])
      differ.push_back("scene " + stored.value("scene", json::object()).dump() + " in the plan, " +
                       plan_json["scene"].dump() + " here");
    if (stored.value("configurations", json::array()) != labels)
      differ.push_back("configurations " + stored.value("configurations", json::array()).dump() +
                       " in the plan, " + labels.dump() + " on this machine");
    if (!differ.empty())
      throw BadInput(
          "--resume " + dir.string() +
          ": this binary or machine contradicts the directory's plan: " + joined(differ, "; ") +
          "; results from two builds or machines are not mixed in one directory");
  }

  // Under mpirun rank 0 alone creates, locks and tidies the directory, after every rank has
  // checked it; the others read it once rank 0 is done.
  mpi::barrier();
  DirectoryLock lock;
  if (writer && resuming) lock = DirectoryLock(dir);  // before anything in it changes
  if (!writer) {
  } else if (!resuming) {
    // The directory appears whole (plan, context, empty records) or not at all.
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    if (const std::string why = writable_directory_problem(parent); !why.empty())
      throw BadInput("results directory " + dir.string() + ": " + why);
    const fs::path staging = parent / ("." + dir.filename().string() + ".creating");
    std::error_code ec;
    fs::remove_all(staging, ec);
    try {
      fs::create_directory(staging);
      replace_file(staging / "plan.json", plan_json.dump(2) + "\n");
      replace_file(staging / "context.json", machine_context(threads).dump(2) + "\n");
      RecordLog{staging / "runs.jsonl"}.sync();
      fs::rename(staging, dir);
      lock = DirectoryLock(dir);
    } catch (const fs::filesystem_error& e) {
      fs::remove_all(staging, ec);
      throw IoError(std::string("cannot create ") + dir.string() + ": " + e.code().message());
    } catch (...) {
      fs::remove_all(staging, ec);
      throw;
    }
  } else {
    // Temporaries of a write a kill cut short (.<file>.tmp.<pid>) are not results.
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos)
        fs::remove(e.path());
    }
    json ctx = parse_json_file(dir / "context.json", "the machine context");
    if (!ctx["resumed"].is_array()) ctx["resumed"] = json::array();
    ctx["resumed"].push_back(machine_context({})["date"]);
    set_damaged_lines_aside(dir);
    replace_file(dir / "context.json", ctx.dump(2) + "\n");
  }
  mpi::barrier();

  std::set<std::string> done;
  if (resuming)
    for (const json& r : read_records(dir / "runs.jsonl"))
      done.insert(record_key(r.value("scene", ""), r.value("variant", ""), r.value("tuning", ""),
                             r.value("threads", 0), r.value("steps", 0L), r.value("repeat", 0),
                             r.value("ranks", 1)));

  // Estimate from a two-step calibration of each configuration; the developing surge makes
  // later steps dearer (about 1.6x the first ones on the dam breaks).
  std::map<std::string, double> per_step;
  double estimate = 0;
  int todo = 0;
  int unestimated = 0;
  for (const Job& it : plan) {
    if (done.count(record_key(scene.name, it.choice.variant_name(), it.choice.tuning.name(),
                              it.choice.threads, cfg.steps, it.repeat, it.ranks)))
      continue;
    ++todo;
    // An mpirun job is not calibrated here: this process must not become an MPI one.
    if (it.spawned) {
      ++unestimated;
      continue;
    }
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
              scene.name.c_str(), initial.size(), cfg.steps, plan.size(), todo,
              dir.string().c_str());
  std::printf("estimate: %.1f minutes (2-step calibration x 1.6 for the developing flow)%s\n",
              estimate / 60,
              unestimated
                  ? (", plus " + std::to_string(unestimated) + " mpirun runs not estimated").c_str()
                  : "");
  std::fflush(stdout);

  RecordLog records(dir / "runs.jsonl");
  int index_in_plan = 0;
  std::size_t written = done.size();
  for (const Job& it : plan) {
    ++index_in_plan;
    const std::string variant = it.choice.variant_name(), tuning = it.choice.tuning.name();
    const std::string key =
        record_key(scene.name, variant, tuning, it.choice.threads, cfg.steps, it.repeat, it.ranks);
    if (done.count(key)) continue;
    const std::string ranks =
        it.ranks > 1 || it.spawned ? " x " + std::to_string(it.ranks) + " ranks" : "";
    std::printf("[%d/%zu] %s%s repeat %d ... ", index_in_plan, plan.size(),
                it.choice.label().c_str(), ranks.c_str(), it.repeat);
    std::fflush(stdout);
    bool interrupted = false;
    json rec;
    if (it.spawned) {
      rec = spawn_mpi_run(dir, scene.name, it.choice, cfg.steps, it.ranks, it.repeat, interrupted);
    } else {
      MeasureRequest request{scene.name,   &params,  &initial, it.choice, cfg.steps, it.repeat,
                             cfg.progress, cfg.stop, {},       {},        {}};
      request.unstable_dir = dir / "unstable";
      request.unstable_stem =
          file_safe(scene.name + "_" + it.choice.label() + "_repeat" + std::to_string(it.repeat));
      rec = measure_run(request, interrupted);
    }
    if (cfg.stop && cfg.stop->load()) interrupted = true;
    if (interrupted) {
      std::printf("interrupted: record discarded\n");
      return 130;
    }
    try {
      records.append(rec.dump());
      records.sync();  // a crash or power cut after this keeps the record
    } catch (const IoError& e) {
      throw IoError(std::string(e.what()) + "; the " + std::to_string(written) +
                    " records before it are intact: " +
                    "free space and continue with mps bench --resume " + dir.string());
    }
    ++written;
  }
  if (!writer) return 0;
  if (const int code = print_summary(dir); code > 0)
    std::printf("summary: the analysis exited %d; the records are intact\n", code);
  std::printf("results in %s\n", dir.string().c_str());
  return 0;
}

}  // namespace mps
