#pragma once
// Trilinear interpolation between the 8 nodes around the point: continuous, second order, and
// the strongest filter of the small scales (the paper's section 5).
#include "coupling/interpolation/interpolation.hpp"

namespace shapeflow::coupling {

class TrilinearInterpolation final : public Interpolation {
 public:
  std::string name() const override { return "trilinear"; }
  AxisWeights axis_weights(const flow::StaggeredGrid& grid, int c, int d, double x) const override;
};

}  // namespace shapeflow::coupling
