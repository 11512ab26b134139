// Shared test helpers: locating the source tree's scenes, and the variants a comparison runs.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "kernels/scene.hpp"
#include "variants/registry.hpp"

namespace mps::test {

inline std::filesystem::path scenes_dir() {
  return std::filesystem::path(MPS_SOURCE_DIR) / "scenes";
}
inline Scene reference_scene(const char* name) {
  return load_scene(name, scenes_dir());
}

// A variant's availability; a variant this build does not hold (x86-64 code, on another
// processor) is unavailable, with that reason.
inline Availability availability_of(const std::string& name) {
  const VariantEntry* v = find_variant(name);
  return v ? v->availability() : Availability{false, name + " is not built for this processor"};
}

// A variant to run: a Highway variant once per target.
struct Runnable {
  const VariantEntry* v;
  std::string isa;  // "" for a variant of one instruction set
  std::string name() const { return std::string(v->info.name) + (isa.empty() ? "" : "@" + isa); }
  SolverOptions options() const {
    SolverOptions o;
    o.isa = isa;
    return o;
  }
};

// The variants this CPU can run, for a test that compares them, each Highway variant once per
// target this CPU runs; each variant it cannot run is named in the test's output with the
// reason, so a comparison never passes silently short.
inline std::vector<Runnable> runnable_variants() {
  std::vector<Runnable> out;
  for (const auto& v : variants()) {
    if (const Availability a = v.availability(); a.available) {
      if (!v.targets)
        out.push_back({&v, ""});
      else
        for (const std::string& t : v.targets()) out.push_back({&v, t});
    } else {
      std::printf("[ NOT RUN  ] %s: %s\n", std::string(v.info.name).c_str(), a.reason.c_str());
      ::testing::Test::RecordProperty("not_run_" + std::string(v.info.name), a.reason);
    }
  }
  return out;
}

// After a comparison: skips the test (its failures still count) when fewer than two different
// implementations ran, the reference included, so comparing a variant with itself never passes.
inline void skip_unless_compared(const std::set<std::string>& ran, const char* what = "") {
  if (ran.size() < 2)
    GTEST_SKIP() << what << (*what ? ": " : "") << "only " << ran.size()
                 << " implementation ran on this CPU; nothing was compared";
}

// f(runnable, threads) for every runnable variant at 1 and 2 threads (a serial one at 1 only),
// each name recorded in `ran` for skip_unless_compared.
template <class F>
void each_runnable_at_one_and_two_threads(std::set<std::string>& ran, F f) {
  for (const Runnable& r : runnable_variants()) {
    ran.insert(r.name());
    for (int threads : {1, 2})
      if (r.v->info.tunable || threads == 1) f(r, threads);
  }
}

}  // namespace mps::test
