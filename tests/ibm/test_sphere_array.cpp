// Momentum balance of a fixed sphere in a periodic box driven by a uniform body force G: once
// steady, the drag on the sphere equals the force on all the fluid in the box, G L^3 (per unit
// density), whatever the resolution (d/h = 8 here).
#include <gtest/gtest.h>

#include <cstdio>

#include "sphere_array_fixture.hpp"

namespace shapeflow::ibm {
namespace {

TEST(SphereArray, DragBalancesTheDrivingForce) {
  const test::ArrayResult r = test::sphere_array(8, 3.0, 160);
  std::printf("d/h = 8: drag %.6f, driving force G L^3 %.6f, ratio %.6f\n", r.drag, r.balance,
              r.drag / r.balance);
  EXPECT_NEAR(r.drag / r.balance, 1.0, 1e-4);
}

}  // namespace
}  // namespace shapeflow::ibm
