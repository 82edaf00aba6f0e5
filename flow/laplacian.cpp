#include "flow/laplacian.hpp"

#include <cmath>

#include "core/error.hpp"

namespace shapeflow::flow {

void StencilRow::add(const std::array<int, 3>& offset, double weight, bool known) {
  for (int e = 0; e < size; ++e)
    if (entries[e].offset == offset) {
      entries[e].weight += weight;
      return;
    }
  if (size == int(entries.size())) throw Error("stencil row overflow");
  entries[size++] = {offset, weight, known};
}

StencilRow laplacian_row(const StaggeredGrid& grid, int c, const std::array<int, 3>& index) {
  StencilRow row;
  row.volume = 1;
  for (int e = 0; e < 3; ++e) row.volume *= grid.control_width(c, e, index[e]);
  const std::array<int, 3> centre{0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    auto add_centre = [&](double weight) {
      row.add(centre, weight);
      row.centre_along[d] += weight;
    };
    const double area = row.volume / grid.control_width(c, d, index[d]);
    const int n = grid.cells(d);
    for (int s : {-1, 1}) {
      std::array<int, 3> offset{0, 0, 0};
      offset[d] = s;
      const int neighbour = index[d] + s;
      const bool beyond_side = !grid.periodic(d) && c != d && (neighbour < 0 || neighbour >= n);
      if (beyond_side) {
        if (c == pressure) continue;  // no flux through a side: d(phi)/dn = 0
        const BoundaryCondition& bc = grid.boundaries().side[d][s > 0];
        if (!bc.tangential_dirichlet()) continue;  // slip, outflow: no tangential stress
        const double side = s > 0 ? grid.axis(d).upper() : grid.axis(d).lower();
        const double y0 = std::abs(grid.node(c, d, index[d]) - side);
        if (n == 1) {  // no second node: the linear gradient
          row.add(offset, area / y0, true);
          add_centre(-area / y0);
          continue;
        }
        // du/dy(0) of the quadratic through (0, u_b), (y0, u_0), (y1, u_1); the outward flux
        // is -A du/dy(0).
        const double y1 = std::abs(grid.node(c, d, index[d] - s) - side);
        const double D = y0 * y1 * (y1 - y0);
        std::array<int, 3> inward{0, 0, 0};
        inward[d] = -s;
        row.add(offset, area * (y1 * y1 - y0 * y0) / D, true);
        add_centre(-area * y1 * y1 / D);
        row.add(inward, area * y0 * y0 / D);
        continue;
      }
      const double distance = std::abs(grid.node(c, d, neighbour) - grid.node(c, d, index[d]));
      const double w = area / distance;
      row.add(offset, w, c == d && grid.boundary_face(c, neighbour));
      add_centre(-w);
    }
  }
  return row;
}

}  // namespace shapeflow::flow
