// Stretched axes: the block is uniform at h, the cells outside grow by at most the ratio (also at
// the ends, which land exactly on the bounds), and a uniform axis has its cells equal.
#include <gtest/gtest.h>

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
