#pragma once
// The paper's eq 20: the polynomial through the 27 nodes around the point (powers 0 to 2 in each
// direction, the 3 x 3 x 3 nodes centred on the nearest), i.e. the tensor product of quadratic
// Lagrange bases on each component's own (possibly stretched) nodes: third order.
#include "coupling/interpolation/interpolation.hpp"

namespace shapeflow::coupling {

class TriquadraticInterpolation final : public Interpolation {
 public:
  std::string name() const override { return "triquadratic"; }
  AxisWeights axis_weights(const flow::StaggeredGrid& grid, int c, int d, double x) const override;
};

}  // namespace shapeflow::coupling
