// Variant, tuning and thread-count resolution with clear errors.
#include "harness/choice.hpp"

#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace mps {

namespace {
std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

std::string SolverChoice::variant_name() const {
  return std::string(variant->info.name) + (isa.empty() ? "" : "@" + isa);
}

std::string SolverChoice::label() const {
  return variant_name() + "/" + tuning.name() + "/threads:" + std::to_string(threads);
}

std::vector<std::string> targets_to_run(const VariantEntry& v,
                                        const std::vector<std::string>& asked, bool every) {
  if (!v.targets) return {""};
  if (!asked.empty()) return asked;
  if (every) return v.targets();
  return {""};
}

std::string SolverChoice::target() const {
  if (!variant->targets) return std::string(variant->info.isa);
  if (!isa.empty()) return isa;
  return variant->targets().front();
}

std::vector<Tuning> tunings_of(const VariantEntry& v) {
  if (!v.info.tunable) return {kSerialTuning};
  std::vector<Tuning> out;
  for (const Tuning& t : kTunings)
    if (t.schedule != Schedule::affinity || v.info.affinity) out.push_back(t);
  return out;
}

SolverChoice resolve_choice(const std::string& variant, const std::string& tuning, int threads,
                            const std::string& isa) {
  const VariantEntry* v = find_variant(variant);
  if (!v) {
    std::string known;
    for (const auto& e : variants()) (known += ' ') += e.info.name;
    throw BadInput("unknown variant '" + variant + "'; known:" + known);
  }
  if (Availability a = v->availability(); !a.available)
    throw BadInput("variant '" + variant + "' cannot run on this machine: " + a.reason);
  Tuning t = default_tuning_of(v->info);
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
  std::string target, asked = isa;
  if (const char* e = std::getenv("MPS_ISA"); asked.empty() && e && *e) asked = e;
  if (!asked.empty() && v->targets) {
    const auto runnable = v->targets();
    const auto same = [&](const std::string& name) { return upper(name) == upper(asked); };
    const auto found = std::find_if(runnable.begin(), runnable.end(), same);
    if (found == runnable.end()) {
      std::string names;
      for (const auto& n : runnable) names += " " + n;
      throw BadInput("variant '" + variant + "' cannot run target '" + asked +
                     "' on this CPU; it runs:" + names);
    }
    target = *found;
  }
  return {v, t, threads, target};
}

int physical_cores() {
  // With OMP_PLACES=cores, libgomp has already made one place per core this process may use
  // (and bound the initial thread to the first, so its affinity mask no longer tells).
  if (const char* places = std::getenv("OMP_PLACES");
      places && std::string(places) == "cores" && omp_get_num_places() > 0)
    return omp_get_num_places();
  // Otherwise: distinct (package, core) pairs among the CPUs this process may run on.
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return omp_get_num_procs();
  std::set<std::pair<int, int>> cores;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &set)) continue;
    const std::string dir = "/sys/devices/system/cpu/cpu" + std::to_string(cpu) + "/topology/";
    int package = -1, core = -1;
    std::ifstream(dir + "physical_package_id") >> package;
    std::ifstream(dir + "core_id") >> core;
    cores.insert({package, core < 0 ? cpu : core});
  }
  return cores.empty() ? omp_get_num_procs() : static_cast<int>(cores.size());
}

}  // namespace mps
