// The machine and build a result was measured on, stamped into every results directory.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mps {

// CPU, cores, ISA, caches, memory, OS, compiler and flags, git commit and dirtiness, OpenMP
// settings and the CPU each thread actually ran on for the given thread counts, likwid, date.
nlohmann::json machine_context(const std::vector<int>& thread_counts);

// The source tree's commit and whether its code (results/ aside) has uncommitted edits.
nlohmann::json git_json();

// The kernel table (with cost models), the variants and the tunings, in table order: what
// `mps list --json` prints and context.json carries, so analysis needs no list of its own.
nlohmann::json catalogue_json();

// Whether likwid-perfctr can count here; reason says why not (e.g. no MSR access in a VM).
struct CounterAccess {
  bool usable = false;
  std::string reason;
};
CounterAccess likwid_counter_access();

// Output of a shell command (stdout and stderr), trimmed; empty when it cannot run.
std::string command_output(const std::string& command);

}  // namespace mps
