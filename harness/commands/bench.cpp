// mps bench: time full simulations for every planned configuration into a results directory.
#include "harness/bench.hpp"

#include <filesystem>
#include <memory>
#include <sstream>

#include "harness/commands/command.hpp"
#include "harness/progress.hpp"

namespace mps::commands {

namespace {

struct BenchArgs {
  BenchConfig config;
  std::string threads, ranks, summarize_dir;
};

std::vector<int> counts(const std::string& list, const std::string& option,
                        const std::string& what) {
  std::vector<int> out;
  if (list.empty() || list == "all") return out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    int n = 0;
    try {
      n = std::stoi(item);
    } catch (const std::exception&) {
    }
    if (n < 1) throw BadInput(option + ": '" + item + "' is not a positive " + what);
    out.push_back(n);
  }
  return out;
}

int bench_command(BenchArgs& a, CLI::App& sub) {
  if (!a.summarize_dir.empty()) {
    if (!std::filesystem::exists(std::filesystem::path(a.summarize_dir) / "runs.jsonl"))
      throw BadInput("--summarize " + a.summarize_dir + ": no runs.jsonl there");
    const int code = print_summary(a.summarize_dir);
    return code < 0 ? kBadInput : code;
  }
  BenchConfig& cfg = a.config;
  cfg.threads = counts(a.threads, "--threads", "thread count");
  cfg.ranks = counts(a.ranks, "--ranks", "rank count");
  if (!cfg.out.empty() && !cfg.resume.empty()) throw BadInput("give --out or --resume, not both");
  for (const char* key :
       {"scene", "variants", "tunings", "threads", "isa", "ranks", "steps", "repeat"})
    if (sub.get_option(std::string("--") + key)->count() > 0) cfg.given.insert(key);
  cfg.progress = progress_wanted();
  cfg.stop = stop_on_signals();
  return run_bench(cfg);
}

}  // namespace

Command add_bench(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  BenchConfig& c = a->config;
  auto* sub =
      app.add_subcommand("bench", "time full simulations for every (variant, tuning, threads)");
  sub->add_option("--scene", c.scene, "scene (default dambreak_41352)");
  sub->add_option("--variants", c.variants, "variants (default: every available one)")
      ->delimiter(',');
  sub->add_option("--tunings", c.tunings,
                  "tunings, space separated, or all (default: each variant's default)");
  sub->add_option("--threads", a->threads,
                  "comma-separated thread counts or all (default: 1, 2, 4, ... and all cores)");
  sub->add_option("--ranks", a->ranks,
                  "hybrid MPI variants: comma-separated rank counts, each run an mpirun job of "
                  "its own, interleaved with the rest (default: the ranks of this process)");
  sub->add_option("--steps", c.steps, "steps per run (default 2000)")->check(kPositive);
  sub->add_option("--isa", c.isas,
                  "Highway variants: the targets, comma-separated, each run side by side as "
                  "variant@TARGET (default: the best this CPU runs)")
      ->delimiter(',');
  sub->add_option("--repeat", c.repeat, "repeats of each configuration (default 1)")
      ->check(kPositive);
  sub->add_option("--out", c.out, "new results directory (default results/<date>-<time>-<host>)");
  sub->add_option("--resume", c.resume,
                  "continue this results directory's stored plan (plan.json), skipping records "
                  "done; other arguments, if given, must agree with the plan");
  sub->add_option("--summarize", a->summarize_dir,
                  "only print the summary of an existing results directory (by the analysis)");
  return {sub, [a, sub] { return bench_command(*a, *sub); }};
}

}  // namespace mps::commands
