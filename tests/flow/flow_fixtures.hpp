#pragma once
// Grids and exact solutions for the flow tests.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/runtime/runtime.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::flow::test {

// Taylor-Green vortex in the periodic box [0, 2 pi]^2 (a few cells deep in z):
// u = sin x cos y F(t), v = -cos x sin y F(t), p = (cos 2x + cos 2y) F(t)^2 / 4, F = exp(-2 nu t).
struct TaylorGreen {
  double nu;
  Vec3 velocity(const Vec3& x, double t) const {
    const double F = std::exp(-2 * nu * t);
    return {std::sin(x.x()) * std::cos(x.y()) * F, -std::cos(x.x()) * std::sin(x.y()) * F, 0.0};
  }
  double pressure(const Vec3& x, double t) const {
    const double F = std::exp(-2 * nu * t);
    return 0.25 * (std::cos(2 * x.x()) + std::cos(2 * x.y())) * F * F;
  }
};

// Two runs' velocities, component by component, as this rank holds them: the largest
// difference unknown by unknown.
inline double largest_difference(const std::array<std::vector<double>, 3>& a,
                                 const std::array<std::vector<double>, 3>& b) {
  double largest = 0;
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < a[c].size(); ++i)
      largest = std::max(largest, std::abs(a[c][i] - b[c][i]));
  return largest;
}

inline StaggeredGrid periodic_box(MPI_Comm comm, int n, int nz = 4) {
  const double L = 2 * pi;
  return StaggeredGrid(comm,
                       {Axis::uniform(0, L, n, true), Axis::uniform(0, L, n, true),
                        Axis::uniform(0, L * nz / n, nz, true)},
                       Boundaries::all_periodic());
}

// Walls at y = 0 and y = height (the upper one moving at wall_speed along x), periodic in x, z.
inline StaggeredGrid channel(MPI_Comm comm, int ny, double height, double wall_speed = 0) {
  Boundaries b = Boundaries::all_periodic();
  b.side[1][0] = BoundaryCondition::wall();
  b.side[1][1] = BoundaryCondition::wall(Vec3(wall_speed, 0, 0));
  return StaggeredGrid(
      comm,
      {Axis::uniform(0, 1, 4, true), Axis::uniform(0, height, ny), Axis::uniform(0, 1, 4, true)},
      b);
}

}  // namespace shapeflow::flow::test
