#pragma once
// Trilinear interpolation between the 8 nodes around the point: continuous, second order, and
// the strongest filter of the small scales (the paper's section 5).
#include "coupling/interpolation/interpolation.hpp"

namespace shapeflow::coupling {

class TrilinearInterpolation final : public Interpolation {
 public:
  std::string name() const override { return "trilinear"; }
  Stencil stencil(const flow::StaggeredGrid& grid, int c, const Vec3& x) const override;
};

}  // namespace shapeflow::coupling
