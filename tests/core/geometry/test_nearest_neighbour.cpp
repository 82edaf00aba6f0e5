#include <gtest/gtest.h>

#include <random>

#include "core/geometry/nearest_neighbour.hpp"

namespace shapeflow {
namespace {

TEST(NearestNeighbour, AgreesWithBruteForce) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> points(500);
  for (auto& p : points) p = Vec3(u(random), u(random), u(random));
  for (double cell : {0.01, 0.1, 0.5}) {
    const auto fast = nearest_neighbour_distances(points, cell);
    for (std::size_t i = 0; i < points.size(); ++i) {
      double best = 1e300;
      for (std::size_t j = 0; j < points.size(); ++j)
        if (j != i) best = std::min(best, (points[i] - points[j]).norm());
      EXPECT_DOUBLE_EQ(fast[i], best);
    }
  }
}

}  // namespace
}  // namespace shapeflow
