// The AoSoA relocation: every non-ghost particle in exactly one slot of its own bucket, empty
// slots 0 / -1, counts that match, and bucket overflow handled without changing results.
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "harness/check.hpp"
#include "kernels/reference.hpp"
#include "tests/test_helpers.hpp"
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

bool aosoa_available() {
  return find_variant("aosoa_avx512")->availability().available;
}

void expect_consistent(const AosoaState& s) {
  const Params& p = s.params;
  std::vector<int> seen(s.size(), 0);
  for (int b = 0; b < p.buckets; ++b) {
    for (int k = 0; k < s.capacity; ++k) {
      const long g = static_cast<long>(b) * s.capacity + k;
      const std::size_t off = AosoaState::block_offset(g);
      const int i = s.slot_index[g];
      if (k >= s.used[b]) {  // empty: index -1, data 0
        ASSERT_EQ(i, AosoaState::kEmpty) << "bucket " << b << " slot " << k;
        for (int c = 0; c < 3; ++c) {
          ASSERT_EQ(s.block_pos[off + 8 * c], 0.0);
          ASSERT_EQ(s.block_vel[off + 8 * c], 0.0);
        }
        ASSERT_EQ(s.block_prs[g], 0.0);
        continue;
      }
      ASSERT_GE(i, 0);
      ++seen[i];
      ASSERT_EQ(s.slot_of[i], g);
      ASSERT_EQ(bucket_of(p, s.p.pos[3 * i], s.p.pos[3 * i + 1], s.p.pos[3 * i + 2]), b);
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(s.block_pos[off + 8 * c], s.p.pos[3 * i + c]);
        ASSERT_EQ(s.block_vel[off + 8 * c], s.p.vel[3 * i + c]);
      }
      if (k > 0) {
        ASSERT_LT(s.slot_index[g - 1], i) << "slots in particle-id order";
      }
    }
    ASSERT_EQ(s.used[b], s.count[b]);
  }
  for (std::size_t i = 0; i < s.size(); ++i) ASSERT_EQ(seen[i], s.p.type[i] == kGhost ? 0 : 1) << i;
}

// Between relocations every kernel keeps the slots a mirror of the AoS arrays: a relocated
// particle's slot holds its current position and velocity, or kLeft once it became a ghost.
void expect_mirrored(const AosoaState& s, const char* after) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const long g = s.slot_of[i];
    if (g < 0) continue;
    if (s.p.type[i] == kGhost) {
      ASSERT_EQ(s.slot_index[g], AosoaState::kLeft) << after << ": particle " << i;
      continue;
    }
    ASSERT_EQ(s.slot_index[g], static_cast<int>(i)) << after;
    const std::size_t off = AosoaState::block_offset(g);
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(s.block_pos[off + 8 * c], s.p.pos[3 * i + c]) << after << ": particle " << i;
      ASSERT_EQ(s.block_vel[off + 8 * c], s.p.vel[3 * i + c]) << after << ": particle " << i;
    }
  }
}

// aosoa_avx512's step kernels, called on its state directly (pressure_output is not a step
// kernel; the phases are timed inside others).
constexpr std::pair<Kernel, void (*)(AosoaState&)> kAosoaKernels[] = {
    {Kernel::bucket, count_into_buckets<AosoaState>},
    {Kernel::relocate, relocate_into_blocks<AosoaState>},
    {Kernel::viscosity, aosoa_avx512::viscosity},
    {Kernel::update1, aosoa_avx512::update1},
    {Kernel::collision, aosoa_avx512::collision},
    {Kernel::pressure, aosoa_avx512::pressure},
    {Kernel::pressure_gradient, aosoa_avx512::pressure_gradient},
    {Kernel::update2, aosoa_avx512::update2},
};

void run_kernel(AosoaState& s, Kernel k) {
  for (const auto& [kernel, function] : kAosoaKernels)
    if (kernel == k) function(s);
}

TEST(Relocation, SlotsMirrorEveryKernelIncludingNewGhosts) {
  if (!aosoa_available()) GTEST_SKIP() << "no AVX-512 here";
  // The cloud has particles that leave the domain in update1 and update2.
  reference::Cloud cloud = reference::make_cloud({.jitter = 0.3, .seed = 9});
  AosoaState s(cloud.params, SolverOptions{});
  s.load(cloud.state);
  const std::size_t ghosts0 = s.ghost_count();
  for (int step = 0; step < 3; ++step)
    for (Kernel k : kStepKernels) {
      run_kernel(s, k);
      if (k != Kernel::bucket) expect_mirrored(s, std::string(name(k)).c_str());
    }
  EXPECT_GT(s.ghost_count(), ghosts0);
}

TEST(Relocation, EveryParticleInOneSlotOfItsBucket) {
  if (!aosoa_available()) GTEST_SKIP() << "no AVX-512 here";
  Scene scene = test::reference_scene("textbook_19136");
  AosoaState s(make_params(scene), SolverOptions{});
  s.load(generate_particles(scene));
  count_into_buckets(s);
  relocate_into_blocks(s);
  expect_consistent(s);
  // After particles move (and buckets empty out and fill up) the next relocation is clean too.
  for (int step = 0; step < 30; ++step)
    for (Kernel k : kStepKernels) run_kernel(s, k);
  count_into_buckets(s);
  relocate_into_blocks(s);
  expect_consistent(s);
  // An overflow in the middle of a run, with live slots: shrink, then the next build grows.
  const long overflows = s.overflows;
  s.allocate(8);
  for (Kernel k : kStepKernels) run_kernel(s, k);
  EXPECT_EQ(s.overflows, overflows + 1);
  EXPECT_GE(s.capacity, s.max_occupancy);
  count_into_buckets(s);
  relocate_into_blocks(s);
  expect_consistent(s);
}

TEST(Relocation, OverflowGrowsTheBlocksAndKeepsTheResults) {
  if (!aosoa_available()) GTEST_SKIP() << "no AVX-512 here";
  Scene scene = test::reference_scene("hydrostatic");
  const Params params = make_params(scene);
  const ParticleSet initial = generate_particles(scene);
  // Capacity 8 where the lattice puts up to 27 particles in a bucket: a crowded start.
  AosoaState s(params, SolverOptions{1, kDefaultTuning, 8, ""});
  s.load(initial);
  EXPECT_EQ(s.capacity, 8);
  count_into_buckets(s);
  EXPECT_EQ(s.overflows, 1);
  EXPECT_GE(s.capacity, s.max_occupancy);
  relocate_into_blocks(s);
  expect_consistent(s);

  std::vector<std::pair<std::string, double>> counters;
  const ParticleSet ref = run_steps(resolve_choice("aos_serial", "", 1), params, initial, 20);
  const ParticleSet got =
      run_steps(resolve_choice("aosoa_avx512", "dynamic,64", 2), params, initial, 20, 8, &counters);
  std::map<std::string, double> c(counters.begin(), counters.end());
  EXPECT_GE(c["bucket_overflows"], 1);
  const StateDifference d = compare_states(ref, got, params.l0);
  EXPECT_TRUE(within(d, CheckTolerances{})) << d.position_l0 << " " << d.velocity;
}

}  // namespace
}  // namespace mps
