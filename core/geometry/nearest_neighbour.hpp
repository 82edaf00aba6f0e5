#pragma once
// Nearest-neighbour distances in a point set, by a uniform hash grid (O(N) for quasi-uniform sets).
#include <vector>

#include "core/math.hpp"

namespace shapeflow {

// For each point, the distance to the nearest other point. `cell` should be about the spacing.
std::vector<double> nearest_neighbour_distances(const std::vector<Vec3>& points, double cell);

}  // namespace shapeflow
