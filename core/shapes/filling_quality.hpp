#pragma once
// How well a multi-sphere filling represents its body: volume and inertia of the union against the
// body's, and the distance between the union's envelope and the true surface.
#include <vector>

#include "core/shapes/shape.hpp"
#include "core/shapes/sphere_filling.hpp"

namespace shapeflow {

struct FillingQuality {
  int spheres = 0;
  double volume_error = 0;          // (V_union - V) / V
  double symmetric_difference = 0;  // |union xor body| / V
  double inertia_error = 0;         // max over the principal axes of |I_union - I| / I
  double max_distance = 0;          // two-sided Hausdorff distance between the surfaces, m
  double rms_distance = 0;          // RMS distance over samples of both surfaces, m
  double sampling_error = 0;        // the body's own volume error on the sampling grid
};

// Volumes and inertia on a grid of `cells` cells along the longest side; distances from samples of
// both surfaces at spacing d_eq / 64.
FillingQuality assess_filling(const Shape& shape, const std::vector<SubSphere>& spheres,
                              int cells = 200);

}  // namespace shapeflow
