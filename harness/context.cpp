// Environment capture: /proc, /sys, uname, git, OpenMP affinity, likwid.
#include "harness/context.hpp"

#include <omp.h>
#include <sched.h>
#include <sys/utsname.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "build_info.hpp"
#include "harness/choice.hpp"
#include "harness/scene_info.hpp"
#include "kernels/kernel_table.hpp"
#include "variants/common/mpi_world.hpp"
#include "variants/registry.hpp"
#include "variants/tuning.hpp"

namespace mps {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string cpuinfo_field(const std::string& field) {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0 && line.find(':') != std::string::npos) {
      std::string v = line.substr(line.find(':') + 1);
      return v.empty() ? v : v.substr(v.find_first_not_of(' '));
    }
  return "";
}

std::string os_name() {
  std::ifstream in("/etc/os-release");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("PRETTY_NAME=", 0) == 0) {
      std::string v = line.substr(12);
      if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.size() - 2);
      return v;
    }
  return "";
}

nlohmann::json caches() {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < 8; ++k) {
    const std::string dir = "/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(k) + "/";
    const std::string size = read_file(dir + "size");
    if (size.empty()) break;
    out.push_back({{"level", read_file(dir + "level")},
                   {"type", read_file(dir + "type")},
                   {"size", size},
                   {"shared_with_cpus", read_file(dir + "shared_cpu_list")}});
  }
  return out;
}

long mem_total_kib() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  long value = 0;
  while (in >> key >> value) {
    if (key == "MemTotal:") return value;
    in.ignore(256, '\n');
  }
  return 0;
}

// The CPU every OpenMP thread of a parallel region runs on, sampled a few times.
nlohmann::json observed_affinity(int threads) {
  omp_set_num_threads(threads);
  std::vector<std::set<int>> cpus(threads);
  for (int round = 0; round < 20; ++round) {
#pragma omp parallel
    {
      volatile double x = 0;
      for (int k = 0; k < 200000; ++k) x = x + k;  // long enough for the scheduler to place us
#pragma omp critical
      cpus[omp_get_thread_num()].insert(sched_getcpu());
    }
  }
  nlohmann::json out = nlohmann::json::array();
  for (int t = 0; t < threads; ++t) out.push_back({{"thread", t}, {"cpus", cpus[t]}});
  return out;
}

const char* env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

}  // namespace

std::string command_output(const std::string& command) {
  std::array<char, 512> buf{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
  if (!pipe) return "";
  while (fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

CounterAccess likwid_counter_access() {
  if (command_output("command -v likwid-perfctr").empty())
    return {false, "likwid-perfctr is not installed"};
  const std::string probe = command_output("likwid-perfctr -g FLOPS_DP -C 0 true");
  for (const char* sign :
       {"Cannot get access to MSRs", "perf_event", "not supported", "ERROR", "Error", "Cannot"})
    if (probe.find(sign) != std::string::npos) {
      std::string first = probe.substr(probe.find(sign));
      return {false, "likwid-perfctr cannot count here: " + first.substr(0, first.find('\n')) +
                         " (hardware counters are not exposed, e.g. in a VM)"};
    }
  return {true, ""};
}

nlohmann::json catalogue_json() {
  nlohmann::json j;
  for (const auto& k : kKernels)
    j["kernels"].push_back({{"name", k.name},
                            {"textbook_name", k.textbook_name},
                            {"phase", k.phase},
                            {"passes", k.cost.neighbour_passes},
                            {"flops_per_candidate", k.cost.flops_per_candidate},
                            {"flops_per_pair", k.cost.flops_per_pair},
                            {"flops_per_particle", k.cost.flops_per_particle},
                            {"bytes_per_candidate", k.cost.bytes_per_candidate},
                            {"bytes_per_particle", k.cost.bytes_per_particle}});
  for (const auto& v : variants()) {
    const Availability a = v.availability();
    nlohmann::json tunings = nlohmann::json::array();
    for (const Tuning& t : tunings_of(v)) tunings.push_back(t.name());
    nlohmann::json sharing = nlohmann::json::object();
    // Empty: the variant's own code for a kernel, and no such work for a phase.
    for (const auto& k : kKernels)
      sharing[std::string(k.name)] = !v.sharing[index(k.id)].empty() ? v.sharing[index(k.id)]
                                     : k.phase                       ? "none"
                                                                     : "own";
    j["variants"].push_back({{"name", v.info.name},
                             {"family", v.info.family},
                             {"layout", v.info.layout},
                             {"parallelism", v.info.parallelism},
                             {"isa", v.info.isa},
                             {"precision", v.info.precision},
                             {"description", v.info.description},
                             {"available", a.available},
                             {"reason", a.reason},
                             {"tunings", tunings},
                             {"default_tuning", default_tuning_of(v.info).name()},
                             {"kernels", sharing}});
    if (v.targets) {  // dispatched: what this CPU runs, best first, and what a run takes by default
      const auto targets = v.targets();
      j["variants"].back()["targets"] = targets;
      j["variants"].back()["target"] =
          a.available ? resolve_choice(std::string(v.info.name), "", 1).target() : "";
    }
  }
  for (const Tuning& t : kTunings) j["tunings"].push_back(t.name());
  // Variant folders this build left out (x86-64 code, on another processor): none on x86-64.
  std::istringstream not_built(build::not_built_variants);
  for (std::string folder; not_built >> folder;)
    j["not_built"]["folders"].push_back("variants/" + folder);
  if (j.contains("not_built")) j["not_built"]["reason"] = build::not_built_reason;
  return j;
}

nlohmann::json git_json() {
  const std::string src = MPS_SOURCE_DIR;
  return {
      {"commit", command_output("git -C '" + src + "' rev-parse HEAD")},
      // results/ is data, and the directory being written is already there: only changes
      // to the code count.
      {"dirty", !command_output("git -C '" + src + "' status --porcelain -- . ':(exclude)results'")
                     .empty()}};
}

nlohmann::json machine_context(const std::vector<int>& thread_counts) {
  nlohmann::json c;
  utsname u{};
  uname(&u);
  const std::string flags = cpuinfo_field("flags");
  nlohmann::json isa = nlohmann::json::array();
  for (const char* f : {"sse4_2", "avx", "avx2", "fma", "avx512f", "avx512dq", "avx512cd",
                        "avx512bw", "avx512vl", "avx512_fp16"})
    if ((" " + flags + " ").find(std::string(" ") + f + " ") != std::string::npos) isa.push_back(f);
  c["cpu"] = {{"model", cpuinfo_field("model name")},
              {"physical_cores", physical_cores()},
              {"logical_cpus", omp_get_num_procs()},
              {"isa", isa},
              {"caches", caches()},
              {"hypervisor", flags.find("hypervisor") != std::string::npos}};
  c["memory_bytes"] = mem_total_kib() * 1024.0;
  c["os"] = {
      {"name", os_name()}, {"kernel", std::string(u.release)}, {"host", std::string(u.nodename)}};
  c["build"] = build_json();
  c["catalogue"] =
      catalogue_json();  // kernel, variant and tuning tables: results describe themselves
  c["git"] = git_json();
  c["openmp"] = {{"OMP_PROC_BIND", env_or_empty("OMP_PROC_BIND")},
                 {"OMP_PLACES", env_or_empty("OMP_PLACES")},
                 {"OMP_NUM_THREADS", env_or_empty("OMP_NUM_THREADS")},
                 {"set_by_harness", std::getenv("MPS_OMP_BINDING_SET") != nullptr}};
  for (int t : thread_counts)
    c["openmp"]["observed_affinity"][std::to_string(t)] = observed_affinity(t);
  // MPI: what the build links and, under mpirun, the job's size and the launcher's binding.
  c["mpi"] = {
      {"built", mpi::built_with_mpi()},
      {"launched_by_mpirun", mpi::launched_by_mpirun()},
      {"ranks", mpi::size()},
      {"library", mpi::library_version()},  // callable before MPI_Init
      {"OMPI_MCA_hwloc_base_binding_policy", env_or_empty("OMPI_MCA_hwloc_base_binding_policy")}};
  const CounterAccess likwid = likwid_counter_access();
  c["likwid"] = {
#ifdef MPS_HAVE_LIKWID
      {"marker_api_compiled", true},
#else
      {"marker_api_compiled", false},
#endif
      {"counters_usable", likwid.usable},
      {"reason", likwid.reason}};
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  c["date"] = date;
  return c;
}

}  // namespace mps
