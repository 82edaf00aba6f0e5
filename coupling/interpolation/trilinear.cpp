#include "coupling/interpolation/trilinear.hpp"

namespace shapeflow::coupling {

Stencil TrilinearInterpolation::stencil(const flow::StaggeredGrid& grid, int c,
                                        const Vec3& point) const {
  const Vec3 x = wrap_into_grid(grid, point);
  Stencil s;
  for (int d = 0; d < 3; ++d) {
    const int i = node_below(grid, c, d, x(d));
    const double lower = grid.node(c, d, i), upper = grid.node(c, d, i + 1);
    const double t = (x(d) - lower) / (upper - lower);
    s.first[d] = i;
    s.count[d] = 2;
    s.weight[d] = {1 - t, t, 0};
  }
  return s;
}

}  // namespace shapeflow::coupling
