#pragma once
// The IBM tests' box: a periodic cube of side `box` centred on the origin, uniform cells of h.
#include <cmath>

#include "flow/staggered_grid.hpp"

namespace shapeflow::ibm::test {

inline flow::StaggeredGrid periodic_cube(MPI_Comm comm, double box, double h) {
  const int n = int(std::lround(box / h));
  const flow::Axis axis = flow::Axis::uniform(-box / 2, box / 2, n, true);
  return flow::StaggeredGrid(comm, {axis, axis, axis}, flow::Boundaries::all_periodic());
}

}  // namespace shapeflow::ibm::test
