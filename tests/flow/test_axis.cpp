// Stretched axes: the block is uniform at h, the cells outside grow by at most the ratio (also at
// the ends, which land exactly on the bounds), and a uniform axis has its cells equal.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "flow/axis.hpp"

namespace shapeflow::flow {
namespace {

TEST(Axis, StretchedGrowsSmoothlyAndLandsOnTheBounds) {
  for (const double ratio : {1.02, 1.05, 1.1, 1.3}) {
    const Axis a = Axis::stretched(-10, 20, -1.3, 2.1, 0.1, ratio);
    EXPECT_DOUBLE_EQ(a.lower(), -10);
    EXPECT_DOUBLE_EQ(a.upper(), 20);
    EXPECT_LE(a.largest_growth(), ratio * (1 + 1e-9)) << ratio;
    EXPECT_NEAR(a.smallest_width(), 0.1, 1e-12);
    for (int i = 0; i < a.cells(); ++i)
      if (a.centre(i) > -1.3 && a.centre(i) < 2.1) {
        EXPECT_NEAR(a.width(i), 0.1, 1e-12);
      }
  }
}

// The channel grid: symmetric, finest at the walls, the first width from the formula, smooth.
TEST(Axis, WallRefinedIsSymmetricAndFinestAtTheWalls) {
  const double beta = 2.0;
  const Axis a = Axis::wall_refined(-1, 1, 48, beta);
  EXPECT_EQ(a.cells(), 48);
  EXPECT_DOUBLE_EQ(a.lower(), -1);
  EXPECT_DOUBLE_EQ(a.upper(), 1);
  for (int i = 0; i <= 48; ++i) EXPECT_NEAR(a.face(i), -a.face(48 - i), 1e-14);
  const double first = 1 + std::tanh(beta * (2.0 / 48 - 1)) / std::tanh(beta);
  EXPECT_NEAR(a.width(0), first, 1e-14);
  EXPECT_NEAR(a.smallest_width(), first, 1e-14);
  EXPECT_NEAR(a.largest_width(), a.width(23), 1e-14);  // at the centre
  // The widths grow monotonically from the walls, by the most between the first two cells.
  for (int i = 0; i < 23; ++i) EXPECT_LT(a.width(i), a.width(i + 1));
  EXPECT_NEAR(a.largest_growth(), a.width(1) / a.width(0), 1e-12);
  EXPECT_THROW(Axis::wall_refined(0, 1, 8, 0.0), Error);
}

// A walled axis of fewer cells than the grid's tabulated ghosts: mirrored ghost centres, then a
// monotone continuation (read beyond the faces before; the sanitizer build caught it).
TEST(Axis, ShortWalledAxisHasMonotoneGhostCentres) {
  const Axis a = Axis::uniform(0, 1, 2);
  EXPECT_DOUBLE_EQ(a.centre_wrapped(-1), -0.25);
  EXPECT_DOUBLE_EQ(a.centre_wrapped(2), 1.25);
  for (int i = -6; i < 8; ++i) EXPECT_LT(a.centre_wrapped(i), a.centre_wrapped(i + 1)) << i;
}

TEST(Axis, UniformAndBadInput) {
  const Axis a = Axis::uniform(0, 2, 8, true);
  EXPECT_EQ(a.cells(), 8);
  EXPECT_DOUBLE_EQ(a.largest_growth(), 1.0);
  EXPECT_DOUBLE_EQ(a.centre_wrapped(-1), -0.125);
  EXPECT_DOUBLE_EQ(a.centre_wrapped(8), 2.125);
  EXPECT_THROW(Axis::stretched(0, 1, 0.5, 0.4, 0.1, 1.1), Error);
  EXPECT_THROW(Axis({0.0, 1.0, 0.5}), Error);
}

}  // namespace
}  // namespace shapeflow::flow
