// mps bench: full simulations for every requested (variant, tuning, threads), one JSONL record
// per measurement, flushed at once, with the machine context beside them.
#pragma once

#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mps {

struct BenchConfig {
  std::string scene = "dambreak_41352";
  std::vector<std::string> variants;  // empty: every available
  std::vector<std::string> tunings;   // empty: each variant's default; "all": every tuning
  std::vector<int> threads;           // empty: 1, 2, 4, ... and the physical core count
  long steps = 2000;
  int repeat = 1;
  std::filesystem::path out;     // a new directory (default results/<date>-<time>-<host>)
  std::filesystem::path resume;  // continue this directory instead
  bool progress = false;
  const std::atomic<bool>* stop = nullptr;
};

// 1, 2, 4, ... below cores, then cores.
std::vector<int> default_thread_list(int cores);

// Runs the plan; returns the exit code (0, 2 bad input, 130 interrupted).
int run_bench(const BenchConfig& config);

// The summary of a directory's records: per configuration median, min, CV, speed-ups;
// warnings for CV above 5 %. Prints it and returns it.
nlohmann::json summarize_results(const std::filesystem::path& dir, bool print);

}  // namespace mps
