#include "flow/convection.hpp"

#include "flow/grid_loops.hpp"

namespace shapeflow::flow {

double convection_at(const StaggeredGrid& grid, int c, const std::array<int, 3>& index,
                     const VelocityView& u) {
  const std::array<double, 3> width{grid.control_width(c, 0, index[0]),
                                    grid.control_width(c, 1, index[1]),
                                    grid.control_width(c, 2, index[2])};
  double total = 0;
  for (int d = 0; d < 3; ++d) {
    const double area = width[(d + 1) % 3] * width[(d + 2) % 3];
    if (d == c) {
      const double minus = 0.5 * (u[c]->at(shifted(index, c, -1)) + u[c]->at(index));
      const double plus = 0.5 * (u[c]->at(index) + u[c]->at(shifted(index, c, 1)));
      total += area * (plus * plus - minus * minus);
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
    auto transported = [&](int face) {
      const double w = grid.face_weight(d, face);
      return (1 - w) * u[c]->at(shifted(index, d, face - 1 - index[d])) +
             w * u[c]->at(shifted(index, d, face - index[d]));
    };
    const int minus = index[d], plus = index[d] + 1;
    total += area * (transport(plus) * transported(plus) - transport(minus) * transported(minus));
  }
  return total;
}

}  // namespace shapeflow::flow
