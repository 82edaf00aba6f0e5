// Stokes drag of a periodic array of spheres against Hasimoto 1959 (J. Fluid Mech. 5:317):
// F / (6 pi mu a U) = 1 / (1 - 1.7601 c^1/3 + c - 1.5593 c^2), U the superficial velocity, c the
// solid fraction (good for c <= 0.05): within 2% at d/h = 16 (issue 4). Box 3 d: c = 0.0194.
#include <gtest/gtest.h>

#include <cstdio>

#include "sphere_array_fixture.hpp"

namespace shapeflow::ibm {
namespace {

TEST(SphereArray, StokesDragMatchesHasimoto) {
  const double box = 3.0, a = 0.5, nu = 1.0;
  const double c = pi / 6 / (box * box * box);
  const test::ArrayResult r = test::sphere_array(16, box, 600);
  const double K = r.drag / (6 * pi * nu * a * r.superficial);
  std::printf("d/h = 16, c = %.4f: K = %.4f, Hasimoto %.4f, error %.2f%%\n", c, K,
              test::hasimoto(c), 100 * (K / test::hasimoto(c) - 1));
  EXPECT_NEAR(K / test::hasimoto(c), 1.0, 0.02);
}

}  // namespace
}  // namespace shapeflow::ibm
