#include "flow/convection.hpp"

#include "flow/grid_loops.hpp"

namespace shapeflow::flow {

namespace {
// The transported value on a face between nodes `below` and `above` carried by `transport`.
double face_value(double below, double above, double central, double transport, double upwinding) {
  if (upwinding == 0) return central;
  return (1 - upwinding) * central + upwinding * (transport >= 0 ? below : above);
}
}  // namespace

double convection_at(const StaggeredGrid& grid, int c, const std::array<int, 3>& index,
                     const VelocityView& u, double upwinding) {
  const std::array<double, 3> width{grid.control_width(c, 0, index[0]),
                                    grid.control_width(c, 1, index[1]),
                                    grid.control_width(c, 2, index[2])};
  double total = 0;
  for (int d = 0; d < 3; ++d) {
    const double area = width[(d + 1) % 3] * width[(d + 2) % 3];
    if (d == c) {
      const double below = u[c]->at(shifted(index, c, -1)), here = u[c]->at(index),
                   above = u[c]->at(shifted(index, c, 1));
      const double minus = 0.5 * (below + here), plus = 0.5 * (here + above);
      total += area * (plus * face_value(here, above, plus, plus, upwinding) -
                       minus * face_value(below, here, minus, minus, upwinding));
      continue;
    }
    // The transporting u_d on the faces d = index[d] (minus) and index[d] + 1 (plus), at the
    // position of this unknown along c (a face of c), from its nodes at index[c] - 1 and index[c].
    const double wc = grid.face_weight(c, index[c]);
    auto transport = [&](int face) {
      const auto at = shifted(index, d, face - index[d]);
      return (1 - wc) * u[d]->at(shifted(at, c, -1)) + wc * u[d]->at(at);
    };
    // The transported u_c on the same faces, from its nodes along d on either side.
    auto transported = [&](int face, double carried) {
      const double w = grid.face_weight(d, face);
      const double below = u[c]->at(shifted(index, d, face - 1 - index[d])),
                   above = u[c]->at(shifted(index, d, face - index[d]));
      return face_value(below, above, (1 - w) * below + w * above, carried, upwinding);
    };
    const int minus = index[d], plus = index[d] + 1;
    const double carried_plus = transport(plus), carried_minus = transport(minus);
    total += area * (carried_plus * transported(plus, carried_plus) -
                     carried_minus * transported(minus, carried_minus));
  }
  return total;
}

}  // namespace shapeflow::flow
