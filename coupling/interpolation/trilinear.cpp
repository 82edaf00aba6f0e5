#include "coupling/interpolation/trilinear.hpp"

namespace shapeflow::coupling {

AxisWeights TrilinearInterpolation::axis_weights(const flow::StaggeredGrid& grid, int c, int d,
                                                 double x) const {
  const int i = node_below(grid, c, d, x);
  const double lower = grid.node(c, d, i), upper = grid.node(c, d, i + 1);
  const double h = upper - lower, t = (x - lower) / h;
  AxisWeights w;
  w.first = i;
  w.count = 2;
  w.value = {1 - t, t, 0};
  w.derivative = {-1 / h, 1 / h, 0};
  return w;
}

}  // namespace shapeflow::coupling
