// Precision against position: the whole dam break moved 1,000 m from the origin. Mixed
// precision (bucket-relative float pairs) must agree with fp64 there as at the origin; pure
// fp32 is reported, and must show why mixed exists.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "harness/check.hpp"
#include "harness/choice.hpp"
#include "kernels/params.hpp"
#include "test_helpers.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

struct Differences {
  StateDifference mixed, fp32;
};

// 40 steps (0.02 s: the column has started to fall) at the given origin, against the layout's
// fp64 variant at the same origin.
Differences at_origin(const std::string& layout, double offset, long steps) {
  Scene scene = test::reference_scene("dambreak_41352");
  scene.origin = {offset, offset, offset};
  const Params params = make_params(scene);
  const ParticleSet initial = generate_particles(scene);
  const ParticleSet ref = run_steps(resolve_choice(layout, "", 2), params, initial, steps);
  auto run = [&](const char* suffix) {
    return compare_states(
        ref, run_steps(resolve_choice(layout + suffix, "", 2), params, initial, steps), params.l0);
  };
  return {run("_mixed"),
          layout.starts_with("nlist_") ? StateDifference{} : run("_fp32")};  // no nlist fp32
}

void print(const std::string& what, const StateDifference& d) {
  std::printf("  %-32s position %.2e l0, velocity %.2e, pressure %.2e, same ghosts %s\n",
              what.c_str(), d.position_l0, d.velocity, d.pressure, d.ghosts_equal ? "yes" : "no");
}

// Mixed precision within its tolerance with the tank at the origin and at 1,000 m, and not
// merely within the bound: as close far away as at the origin.
void expect_mixed_as_close_far_away(const std::string& layout, long steps, const Differences& near,
                                    const Differences& far) {
  std::printf("%s, against fp64 after %ld steps of dambreak_41352:\n", layout.c_str(), steps);
  print("mixed at the origin", near.mixed);
  print("mixed at 1,000 m", far.mixed);
  const CheckTolerances tol = CheckTolerances::for_steps(steps, "mixed");
  EXPECT_TRUE(within(near.mixed, tol)) << layout;
  EXPECT_TRUE(within(far.mixed, tol)) << layout;
  EXPECT_LT(far.mixed.position_l0, 2 * near.mixed.position_l0) << layout;
  EXPECT_LT(far.mixed.velocity, 2 * near.mixed.velocity) << layout;
  EXPECT_LT(far.mixed.pressure, 2 * near.mixed.pressure) << layout;
}

TEST(Precision, MixedDoesNotDependOnWhereTheTankSits) {
  if (!test::availability_of("aosoa_avx512_mixed").available) GTEST_SKIP() << "no AVX-512";
  const long steps = 40;
  for (const std::string layout : {"aosoa_avx512", "soa_avx512"}) {
    const Differences near = at_origin(layout, 0.0, steps), far = at_origin(layout, 1000.0, steps);
    expect_mixed_as_close_far_away(layout, steps, near, far);
    print("fp32 at the origin", near.fp32);
    print("fp32 at 1,000 m", far.fp32);
    // fp32 passes at the origin, and at 1,000 m (float spacing 6e-5 m = 3e-3 l0) it does not.
    EXPECT_TRUE(within(near.fp32, CheckTolerances::for_steps(steps, "fp32"))) << layout;
    EXPECT_FALSE(within(far.fp32, CheckTolerances::for_steps(steps, "fp32"))) << layout;
  }
}

// The list variants' mixed precision keeps float coordinates relative to the domain's corner,
// so it too must not care where the tank sits.
TEST(Precision, NlistMixedDoesNotDependOnWhereTheTankSits) {
  const long steps = 40;
  for (const std::string layout : {"nlist_hwy", "nlist_avx512"}) {
    if (const Availability a = test::availability_of(layout + "_mixed"); !a.available)
      GTEST_SKIP() << layout << "_mixed: " << a.reason;
    const Differences near = at_origin(layout, 0.0, steps), far = at_origin(layout, 1000.0, steps);
    expect_mixed_as_close_far_away(layout, steps, near, far);
  }
}

}  // namespace
}  // namespace mps
