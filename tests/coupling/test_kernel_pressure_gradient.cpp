// coupling/kernel_pressure_gradient: model A's pressure-gradient force through the void
// fraction's kernel (docs/coupling.md, "A conservative model A"). Summed over the particles, V_p
// times it is sum_f (1 - eps_f) V_f grad p_f over the inner faces, so that with the gas's
// -eps_f V_f grad p_f (eps_f the mean of the face's two cells, as coupling/momentum_source.cpp
// divides by it) the two phases feel the whole -sum_f V_f grad p_f: exact to rounding on uniform
// axes, next to walls and across periodic sides, on every number of ranks. A linear pressure gives
// every particle whose kernel stays off the sides the gradient itself.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

#include "coupling/kernel_pressure_gradient.hpp"
#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"
#include "tests/coupling/coupling_fixtures.hpp"

namespace shapeflow::coupling {
namespace {

constexpr double density = 1.2;

// Uniform axes (the identity's face volumes are the means of their cells' only there): periodic
// along x, walls across y and z.
flow::StaggeredGrid uniform_box() {
  flow::Boundaries b = flow::Boundaries::all_periodic();
  for (int d : {1, 2}) b.side[d][0] = b.side[d][1] = flow::BoundaryCondition::wall();
  return flow::StaggeredGrid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 0.08, 8, true), flow::Axis::uniform(0, 0.06, 6, false),
       flow::Axis::uniform(0, 0.05, 5, false)},
      b);
}

template <class Pressure>
PetscVecHandle pressure_field(const flow::StaggeredGrid& grid, Pressure p) {
  PetscVecHandle field;
  PETSC_CHECK(DMCreateGlobalVector(grid.dm(), field.out()));
  flow::OwnedField values(grid.dm(), field);
  flow::for_owned(grid, [&](const std::array<int, 3>& n) { values(n[0], n[1], n[2]) = p(n); });
  return field;
}

TEST(KernelPressureGradient, ThePhasesTogetherFeelTheWholePressureDrop) {
  const auto grid = uniform_box();
  VoidFraction kernel(grid, 0.01);
  test::ParticleScatter scatter;
  scatter.add_to(kernel, grid);
  kernel.assemble();
  ASSERT_EQ(kernel.clamped(), 0);  // a held cell breaks the identity
  const PetscVecHandle p = pressure_field(grid, [](const std::array<int, 3>& n) {
    return 1 + std::sin(0.7 * n[0] + 1.3 * n[1]) * std::cos(0.9 * n[2]) + 0.1 * n[1] + 0.3 * n[2];
  });
  const KernelPressureGradient gradient(grid, p, density, kernel);
  // Per axis: the particles' sum_p V_p <grad p>_p, the gas's sum_f eps_f V_f grad p_f, the
  // whole sum_f V_f grad p_f, and sum_f V_f |grad p_f| for the scale.
  double sums[4][3] = {};
  scatter.for_each(grid, false, [&](const dem::ParticleType& t, const Vec3& x, const Quat& q) {
    const Vec3 g = gradient.at(t, x, q);
    for (int d = 0; d < 3; ++d) sums[0][d] += t.mass / t.density * g(d);
  });
  {
    const flow::LocalField pressure(grid.dm(), p), eps(grid.dm(), kernel.voidage());
    flow::for_owned(grid, [&](const std::array<int, 3>& n) {
      for (int d = 0; d < 3; ++d) {  // the face below cell n along d, each face once
        if (grid.boundary_face(d, n[d])) continue;
        const std::array<int, 3> m = flow::shifted(n, d, -1);
        const double g = density * (pressure.at(n) - pressure.at(m)) /
                         (grid.node(flow::pressure, d, n[d]) - grid.node(flow::pressure, d, m[d]));
        double volume = 1;
        for (int e = 0; e < 3; ++e) volume *= grid.control_width(d, e, n[e]);
        sums[1][d] += 0.5 * (eps.at(n) + eps.at(m)) * volume * g;
        sums[2][d] += volume * g;
        sums[3][d] += volume * std::abs(g);
      }
    });
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 12, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  for (int d = 0; d < 3; ++d) {
    const double gap = sums[0][d] + sums[1][d] - sums[2][d];
    std::printf("along %c: particles %.6e, gas %.6e, whole %.6e N/m^3 m^3: off by %.1e of %.3e\n",
                "xyz"[d], sums[0][d], sums[1][d], sums[2][d], gap, sums[3][d]);
    EXPECT_GT(std::abs(sums[0][d]), 1e-4 * sums[3][d]);  // the particles take a share
    EXPECT_NEAR(gap, 0, 1e-13 * sums[3][d]);
  }
}

TEST(KernelPressureGradient, ALinearPressureGivesItsGradientAwayFromTheSides) {
  const auto grid = uniform_box();
  VoidFraction kernel(grid, 0.01);
  const Vec3 slope(0, -20, 50);  // per unit density, 1/s^2 m; none along the periodic x
  const PetscVecHandle p = pressure_field(grid, [&](const std::array<int, 3>& n) {
    return slope.dot(grid.position(flow::pressure, n[0], n[1], n[2]));
  });
  const KernelPressureGradient gradient(grid, p, density, kernel);
  test::ParticleScatter scatter;
  int checked = 0;
  scatter.for_each(grid, false, [&](const dem::ParticleType& t, const Vec3& x, const Quat& q) {
    // Kernels (b = 10 mm, a rod's spheres up to 2 mm off its centre) off the first and last
    // cells along y and z: only inner faces in their cells' gradients.
    if (x.y() < 0.022 || x.y() > 0.038 || x.z() < 0.022 || x.z() > 0.028) return;
    EXPECT_LT((gradient.at(t, x, q) - density * slope).norm(), 1e-12 * density * slope.norm())
        << x.transpose();
    ++checked;
  });
  int total = checked;
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_GT(total, 5);
}

TEST(KernelPressureGradient, NamesItsForms) {
  EXPECT_EQ(pressure_force("kernel"), PressureForce::kernel);
  EXPECT_EQ(pressure_force("interpolated"), PressureForce::interpolated);
  EXPECT_THROW(pressure_force("kernal"), InputError);
}

}  // namespace
}  // namespace shapeflow::coupling
