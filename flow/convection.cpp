#include "flow/convection.hpp"

#include "flow/grid_loops.hpp"

namespace shapeflow::flow {

namespace {
// Linear interpolation weight of the upper node for x between nodes a and b.
double weight_upper(double a, double b, double x) {
  return (x - a) / (b - a);
}
}  // namespace

double convection_at(const StaggeredGrid& grid, int c, const std::array<int, 3>& index,
                     const VelocityView& u) {
  double volume = 1;
  for (int e = 0; e < 3; ++e) volume *= grid.control_width(c, e, index[e]);
  double total = 0;
  for (int d = 0; d < 3; ++d) {
    const double area = volume / grid.control_width(c, d, index[d]);
    if (d == c) {
      const double minus = 0.5 * (u[c]->at(shifted(index, c, -1)) + u[c]->at(index));
      const double plus = 0.5 * (u[c]->at(index) + u[c]->at(shifted(index, c, 1)));
      total += area * (plus * plus - minus * minus);
      continue;
    }
    // The transporting u_d on the faces d = index[d] (minus) and index[d] + 1 (plus), at the
    // position of this unknown along c (a face of c), from its nodes at index[c] - 1 and index[c].
    const double xc = grid.node(c, c, index[c]);
    const double wc = weight_upper(grid.node(d, c, index[c] - 1), grid.node(d, c, index[c]), xc);
    auto transport = [&](int face) {
      const auto at = shifted(index, d, face - index[d]);
      return (1 - wc) * u[d]->at(shifted(at, c, -1)) + wc * u[d]->at(at);
    };
    // The transported u_c on the same faces, from its nodes along d on either side.
    auto transported = [&](int face) {
      const double xf = grid.node(d, d, face);
      const double a = grid.node(c, d, face - 1), b = grid.node(c, d, face);
      const double w = weight_upper(a, b, xf);
      return (1 - w) * u[c]->at(shifted(index, d, face - 1 - index[d])) +
             w * u[c]->at(shifted(index, d, face - index[d]));
    };
    const int minus = index[d], plus = index[d] + 1;
    total += area * (transport(plus) * transported(plus) - transport(minus) * transported(minus));
  }
  return total;
}

}  // namespace shapeflow::flow
