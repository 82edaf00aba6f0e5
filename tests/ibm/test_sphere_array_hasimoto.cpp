// Stokes drag of a periodic array of spheres against Hasimoto 1959 (J. Fluid Mech. 5:317):
// F / (6 pi mu a U) = 1 / (1 - 1.7601 c^1/3 + c - 1.5593 c^2), U the superficial velocity, c the
// solid fraction (good for c <= 0.05): within 2% at d/h = 16 (issue 4). Box 3 d: c = 0.0194.
#include <gtest/gtest.h>

#include <cstdio>

#include "sphere_array_fixture.hpp"

namespace shapeflow::ibm {
namespace {

// K = F / (6 pi mu a U) of the array at d/h = 16 over Hasimoto's, printed with the passes taken.
double drag_over_hasimoto(const ForcingSettings& forcing, double* superficial) {
  const double box = 3.0, a = 0.5, nu = 1.0;
  const double c = pi / 6 / (box * box * box);
  const test::ArrayResult r = test::sphere_array(16, box, 600, forcing);
  const double K = r.drag / (6 * pi * nu * a * r.superficial);
  std::printf("d/h = 16, c = %.4f, %.1f passes per step: K = %.4f, Hasimoto %.4f, error %.2f%%\n",
              c, r.passes_per_step, K, test::hasimoto(c), 100 * (K / test::hasimoto(c) - 1));
  *superficial = r.superficial;
  return K / test::hasimoto(c);
}

TEST(SphereArray, StokesDragMatchesHasimoto) {
  double superficial = 0;
  EXPECT_NEAR(drag_over_hasimoto({}, &superficial), 1.0, 0.02);  // three passes
}

// The same with the passes of `shapeflow ibm`'s case defaults (ibm.pass_tolerance 1e-3 of the
// stream, at most 50 passes; docs/ibm.md "How many passes"): the superficial velocity is about
// 0.016 here, so the tolerance is 1.6e-5. Stokes flow is where the passes mattered most (the
// spheroid at Re 0.1 gained 3% of C_D from them), and this is its exact value: within 2% too.
TEST(SphereArray, StokesDragMatchesHasimotoWithTheCasePassRule) {
  double superficial = 0;
  const ForcingSettings rule{.iterations = 3, .max_iterations = 50, .pass_tolerance = 1.6e-5};
  EXPECT_NEAR(drag_over_hasimoto(rule, &superficial), 1.0, 0.02);
  EXPECT_NEAR(superficial, 0.016, 0.002);  // the scale the tolerance was set from
}

}  // namespace
}  // namespace shapeflow::ibm
