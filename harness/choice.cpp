// Variant, tuning and thread-count resolution with clear errors.
#include "harness/choice.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace mps {

std::string SolverChoice::label() const {
  return std::string(variant->info.name) + "/" + tuning.name() + "/threads:" + std::to_string(threads);
}

std::vector<Tuning> tunings_of(const VariantEntry& v) {
  if (!v.info.tunable) return {kSerialTuning};
  return {kTunings.begin(), kTunings.end()};
}

SolverChoice resolve_choice(const std::string& variant, const std::string& tuning, int threads) {
  const VariantEntry* v = find_variant(variant);
  if (!v) {
    std::string known;
    for (const auto& e : variants()) (known += ' ') += e.info.name;
    throw BadInput("unknown variant '" + variant + "'; known:" + known);
  }
  if (Availability a = v->availability(); !a.available)
    throw BadInput("variant '" + variant + "' cannot run on this machine: " + a.reason);
  Tuning t = v->info.tunable ? kDefaultTuning : kSerialTuning;
  if (!tuning.empty()) {
    auto parsed = tuning_from_name(tuning);
    const auto allowed = tunings_of(*v);
    if (!parsed || std::find(allowed.begin(), allowed.end(), *parsed) == allowed.end()) {
      std::string names;
      for (const Tuning& a : allowed) names += " " + a.name();
      throw BadInput("variant '" + variant + "' has no tuning '" + tuning + "'; it takes:" + names);
    }
    t = *parsed;
  }
  if (threads < 1) throw BadInput("--threads must be at least 1");
  if (!v->info.tunable && threads != 1)
    throw BadInput("variant '" + variant + "' is serial: it runs on 1 thread only");
  return {v, t, threads};
}

int physical_cores() {
  // Distinct (physical id, core id) pairs; falls back to the online CPUs.
  std::ifstream in("/proc/cpuinfo");
  std::set<std::pair<int, int>> cores;
  std::string line;
  int physical = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line.substr(line.find(':') == std::string::npos ? 0 : line.find(':') + 1));
    if (line.rfind("physical id", 0) == 0) ls >> physical;
    if (line.rfind("core id", 0) == 0) {
      int core = 0;
      ls >> core;
      cores.insert({physical, core});
    }
  }
  if (!cores.empty()) return static_cast<int>(cores.size());
  return static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
}

}  // namespace mps
