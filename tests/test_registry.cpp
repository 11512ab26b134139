// The registry's shape: families are the variants/ folders, one-line descriptions, and
// TableSolver's defaults for the kernels a layout leaves out of its table.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "build_info.hpp"
#include "variants/common/table_solver.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

namespace fs = std::filesystem;

const fs::path kVariantsDir = fs::path(MPS_SOURCE_DIR) / "variants";

TEST(Registry, EveryFamilyIsAVariantFolder) {
  for (const VariantEntry& v : variants()) {
    ASSERT_FALSE(v.info.family.empty()) << v.info.name;
    EXPECT_TRUE(fs::is_regular_file(kVariantsDir / v.info.family / "variant.cpp"))
        << v.info.name << ": family " << v.info.family;
  }
}

TEST(Registry, EveryVariantFolderRegistersItsFamily) {
  std::set<std::string> families, not_built;
  for (const VariantEntry& v : variants()) families.insert(std::string(v.info.family));
  std::istringstream left_out(build::not_built_variants);
  for (std::string folder; left_out >> folder;) not_built.insert(folder);
  int folders = 0;
  for (const auto& entry : fs::directory_iterator(kVariantsDir)) {
    const std::string folder = entry.path().filename().string();
    if (!entry.is_directory() || folder == "common") continue;
    ++folders;
    EXPECT_TRUE(families.count(folder) || not_built.count(folder))
        << "variants/" << folder << " registers no variant of its family";
  }
  EXPECT_GT(folders, 1);
}

// The techniques are the family's docs page; the registry says what a variant is in a line.
TEST(Registry, DescriptionsAreOneLine) {
  for (const VariantEntry& v : variants()) {
    EXPECT_FALSE(v.info.description.empty()) << v.info.name;
    EXPECT_EQ(v.info.description.find('\n'), std::string_view::npos) << v.info.name;
    EXPECT_LE(v.info.description.size(), 100u) << v.info.name << ": " << v.info.description;
  }
}

// A layout that records which of its kernels ran, and how often.
struct RecordingState {
  Params params{};
  ParticleSet p;
  std::array<int, kKernelCount> calls{};
  RecordingState(const Params& prm, const SolverOptions&) : params(prm) {}
  void load(const ParticleSet& s) { p = s; }
  const ParticleSet& canonical() { return p; }
  ParticleView view(std::size_t i) const { return view_of(p, i); }
  std::size_t size() const { return p.size(); }
  std::size_t ghost_count() const { return 0; }
  std::vector<std::pair<std::string, double>> counters() const {
    std::vector<std::pair<std::string, double>> out;
    for (const auto& k : kKernels) out.emplace_back(std::string(k.name), calls[index(k.id)]);
    return out;
  }
};

template <Kernel K>
void record(RecordingState& s) {
  ++s.calls[index(K)];
}

// Every kernel of the step but relocate, and not pressure_output.
KernelFunctions<RecordingState> own_kernels() {
  return kernel_functions<RecordingState>({
      {Kernel::bucket, &record<Kernel::bucket>},
      {Kernel::viscosity, &record<Kernel::viscosity>},
      {Kernel::update1, &record<Kernel::update1>},
      {Kernel::collision, &record<Kernel::collision>},
      {Kernel::pressure, &record<Kernel::pressure>},
      {Kernel::pressure_gradient, &record<Kernel::pressure_gradient>},
      {Kernel::update2, &record<Kernel::update2>},
  });
}

double calls_of(const Solver& s, Kernel k) {
  for (const auto& [name, value] : s.counters())
    if (name == mps::name(k)) return value;
  return -1;
}

TEST(TableSolver, PressureOutputDefaultsToPressureRelocateAndPhasesToNothing) {
  auto solver = make_table_solver<RecordingState>(Params{}, SolverOptions{}, false, own_kernels());
  solver->run(Kernel::pressure_output);
  solver->run(Kernel::relocate);
  for (const auto& k : kKernels)
    if (k.phase) solver->run(k.id);
  EXPECT_EQ(calls_of(*solver, Kernel::pressure), 1);
  EXPECT_EQ(calls_of(*solver, Kernel::pressure_output), 0);
  for (const auto& k : kKernels)
    if (k.id != Kernel::pressure) EXPECT_EQ(calls_of(*solver, k.id), 0) << k.name;
}

TEST(TableSolver, ALayoutsOwnRelocateAndPressureOutputAreKept) {
  auto f = own_kernels();
  f[index(Kernel::relocate)] = &record<Kernel::relocate>;
  f[index(Kernel::pressure_output)] = &record<Kernel::pressure_output>;
  auto solver = make_table_solver<RecordingState>(Params{}, SolverOptions{}, false, f);
  solver->run(Kernel::pressure_output);
  solver->run(Kernel::relocate);
  EXPECT_EQ(calls_of(*solver, Kernel::pressure_output), 1);
  EXPECT_EQ(calls_of(*solver, Kernel::relocate), 1);
  EXPECT_EQ(calls_of(*solver, Kernel::pressure), 0);
}

TEST(TableSolver, AMissingStepKernelIsRefused) {
  for (Kernel k : kStepKernels) {
    if (k == Kernel::relocate) continue;
    auto f = own_kernels();
    f[index(k)] = nullptr;
    EXPECT_THROW(make_table_solver<RecordingState>(Params{}, SolverOptions{}, false, f),
                 std::logic_error)
        << name(k);
  }
}

// The registry notes each defaulted kernel, and keeps a note the variant wrote itself.
TEST(TableSolver, DefaultsAreDescribed) {
  VariantEntry e{};
  e.sharing[index(Kernel::relocate)] = "none: its own reason";
  describe_defaults(e, own_kernels());
  EXPECT_EQ(e.sharing[index(Kernel::pressure_output)], "same code as pressure");
  EXPECT_EQ(e.sharing[index(Kernel::relocate)], "none: its own reason");
  EXPECT_TRUE(e.sharing[index(Kernel::pressure)].empty());
}

}  // namespace
}  // namespace mps
