#include "coupling/interpolation/triquadratic.hpp"

#include <algorithm>

namespace shapeflow::coupling {

Stencil TriquadraticInterpolation::stencil(const flow::StaggeredGrid& grid, int c,
                                           const Vec3& point) const {
  const Vec3 x = wrap_into_grid(grid, point);
  Stencil s;
  for (int d = 0; d < 3; ++d) {
    // The nearest node is the middle one of the three, kept one node inside the usable ones.
    int i = node_below(grid, c, d, x(d));
    if (x(d) - grid.node(c, d, i) > grid.node(c, d, i + 1) - x(d)) ++i;
    const auto [first, last] = usable_nodes(grid, c, d);
    i = std::clamp(i, first + 1, last - 1);
    const double x0 = grid.node(c, d, i - 1), x1 = grid.node(c, d, i), x2 = grid.node(c, d, i + 1);
    const double p = x(d);
    // Quadratic Lagrange bases through x0, x1, x2.
    s.first[d] = i - 1;
    s.count[d] = 3;
    s.weight[d] = {(p - x1) * (p - x2) / ((x0 - x1) * (x0 - x2)),
                   (p - x0) * (p - x2) / ((x1 - x0) * (x1 - x2)),
                   (p - x0) * (p - x1) / ((x2 - x0) * (x2 - x1))};
  }
  return s;
}

}  // namespace shapeflow::coupling
