#include "coupling/interpolation/triquadratic.hpp"

#include <algorithm>

namespace shapeflow::coupling {

AxisWeights TriquadraticInterpolation::axis_weights(const flow::StaggeredGrid& grid, int c, int d,
                                                    double p) const {
  // The nearest node is the middle one of the three, kept one node inside the usable ones.
  int i = node_below(grid, c, d, p);
  if (p - grid.node(c, d, i) > grid.node(c, d, i + 1) - p) ++i;
  const auto [first, last] = usable_nodes(grid, c, d);
  i = std::clamp(i, first + 1, last - 1);
  const double x0 = grid.node(c, d, i - 1), x1 = grid.node(c, d, i), x2 = grid.node(c, d, i + 1);
  // Quadratic Lagrange bases through x0, x1, x2, and their derivatives.
  const double d0 = (x0 - x1) * (x0 - x2), d1 = (x1 - x0) * (x1 - x2), d2 = (x2 - x0) * (x2 - x1);
  AxisWeights w;
  w.first = i - 1;
  w.count = 3;
  w.value = {(p - x1) * (p - x2) / d0, (p - x0) * (p - x2) / d1, (p - x0) * (p - x1) / d2};
  w.derivative = {(2 * p - x1 - x2) / d0, (2 * p - x0 - x2) / d1, (2 * p - x0 - x1) / d2};
  return w;
}

}  // namespace shapeflow::coupling
