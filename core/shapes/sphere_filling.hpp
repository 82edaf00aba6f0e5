#pragma once
// Multi-sphere fillings (Langston et al. 2004; the paper's Figure 4): N overlapping spheres of
// varying radii whose union approximates the body, for contact detection in the DEM.
//
// Algorithm (docs/shapes.md):
//   1. Greedy seeding on the medial axis: repeatedly put the largest inscribed sphere at the
//   deepest
//      interior sample point that no sphere covers yet.
//   2. Least-squares fit of the union's signed distance, min_i (|x - c_i| - r_i), to the body's
//      signed distance at samples in a band around the surface (area-weighted), by Levenberg-
//      Marquardt. Each residual depends on one sphere only, so the normal equations are
//      block-diagonal (4 x 4 per sphere) and an iteration costs O(samples).
//   3. A sphere left with no samples (swallowed by its neighbours) is re-seeded where the body is
//      least covered, and the fit repeated.
#include <vector>

#include "core/shapes/shape.hpp"

namespace shapeflow {

struct SubSphere {
  Vec3 centre;
  double radius;
};

struct FillingOptions {
  int max_iterations = 400;
  int reseed_rounds = 6;
  double sample_spacing = 0;  // along the surface; 0: d_eq / 24
};

std::vector<SubSphere> fill_with_spheres(const Shape& shape, int count,
                                         const FillingOptions& options = {});

// Signed distance of the union of spheres: exact outside, a lower bound of the depth inside.
double union_signed_distance(const std::vector<SubSphere>& spheres, const Vec3& x);

}  // namespace shapeflow
