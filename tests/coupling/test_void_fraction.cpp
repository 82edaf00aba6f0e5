// coupling/void_fraction: the solid volume of the particles spread over the cells (issue 8). The
// total is the particles' volume to rounding, also next to walls (the kernel mirrored) and across
// periodic sides, for spheres and clumps; a lattice at the kernel's spacing gives a uniform field
// (the cosine kernel's partition of unity); no value leaves (0, 1]; and the field on two ranks is
// the one-rank field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/shapes/primitives.hpp"
#include "coupling/void_fraction.hpp"
#include "flow/field_access.hpp"
#include "tests/coupling/coupling_fixtures.hpp"

namespace shapeflow::coupling {
namespace {

std::array<flow::Axis, 3> bed_axes() {
  return {flow::Axis::uniform(0, 0.08, 8, true), flow::Axis::wall_refined(0, 0.06, 8, 0.8),
          flow::Axis::uniform(0, 0.05, 5, true)};
}

flow::StaggeredGrid bed_grid(MPI_Comm comm) {
  flow::Boundaries b = flow::Boundaries::all_periodic();
  b.side[1][0] = b.side[1][1] = flow::BoundaryCondition::wall();
  return flow::StaggeredGrid(comm, bed_axes(), b);
}

using test::in_my_cells;

double widest_cell(const flow::StaggeredGrid& grid) {
  double widest = 0;
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < grid.cells(d); ++i) widest = std::max(widest, grid.axis(d).width(i));
  return widest;
}

using Scatter = test::ParticleScatter;

// The scatter's particles spread over the bed's grid by a kernel of the widest cell's half-width.
struct ScatteredField {
  flow::StaggeredGrid grid = bed_grid(MPI_COMM_WORLD);
  VoidFraction field{grid, widest_cell(grid)};
  Scatter scatter;
  ScatteredField() {
    scatter.add_to(field, grid);
    field.assemble();
  }
};

TEST(VoidFraction, TotalIsTheParticlesVolumeNextToWallsAndAcrossPeriodicSides) {
  const ScatteredField scattered;
  const auto& [grid, field, scatter] = scattered;
  const double total = field.total_solid_volume();
  std::printf("solid volume %.15e m^3 against the particles' %.15e (%.1e)\n", total, scatter.volume,
              total / scatter.volume - 1);
  EXPECT_NEAR(total, scatter.volume, 1e-13 * scatter.volume);
  EXPECT_EQ(field.clamped(), 0);
  double lowest = 1, highest = 0;
  const flow::OwnedField voidage(grid.dm(), field.voidage());
  const flow::IndexRange& o = grid.owned();
  for (int k = o.begin[2]; k < o.end[2]; ++k)
    for (int j = o.begin[1]; j < o.end[1]; ++j)
      for (int i = o.begin[0]; i < o.end[0]; ++i) {
        lowest = std::min(lowest, voidage(i, j, k));
        highest = std::max(highest, voidage(i, j, k));
      }
  EXPECT_GT(lowest, 0);
  EXPECT_LE(highest, 1);
  EXPECT_LT(lowest, 1);  // the particles are there
}

TEST(VoidFraction, LatticeAtTheKernelSpacingGivesAUniformField) {
  // One sphere per cell, off the cell centres: the cosine kernel's copies b apart sum to one.
  const double h = 0.01;
  const flow::StaggeredGrid grid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 8 * h, 8, true), flow::Axis::uniform(0, 6 * h, 6, true),
       flow::Axis::uniform(0, 5 * h, 5, true)},
      flow::Boundaries::all_periodic());
  VoidFraction field(grid, h);
  const double volume = pi / 6 * std::pow(4e-3, 3);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 8; ++i) {
        const Vec3 x = h * Vec3(i + 0.13, j + 0.71, k + 0.42);
        if (in_my_cells(grid, x)) field.add_sphere(x, volume);
      }
  field.assemble();
  const flow::OwnedField solid(grid.dm(), field.solid_fraction());
  const flow::IndexRange& o = grid.owned();
  for (int k = o.begin[2]; k < o.end[2]; ++k)
    for (int j = o.begin[1]; j < o.end[1]; ++j)
      for (int i = o.begin[0]; i < o.end[0]; ++i)
        EXPECT_NEAR(solid(i, j, k), volume / (h * h * h), 1e-14) << i << " " << j << " " << k;
}

TEST(VoidFraction, CrowdedCellsAreHeldAtTheMinimumVoidage) {
  const auto grid = bed_grid(MPI_COMM_WORLD);
  VoidFraction field(grid, widest_cell(grid), 0.3);
  const Vec3 x(0.045, 0.03, 0.025);
  if (in_my_cells(grid, x)) field.add_sphere(x, 1e-3);  // ten times a cell
  field.assemble();
  EXPECT_GT(field.clamped(), 0);
  const flow::OwnedField voidage(grid.dm(), field.voidage());
  const flow::IndexRange& o = grid.owned();
  for (int k = o.begin[2]; k < o.end[2]; ++k)
    for (int j = o.begin[1]; j < o.end[1]; ++j)
      for (int i = o.begin[0]; i < o.end[0]; ++i) EXPECT_GE(voidage(i, j, k), 0.3);
}

TEST(VoidFraction, RefusesKernelsNarrowerThanACellOrWiderThanTheGhosts) {
  const auto grid = bed_grid(MPI_COMM_WORLD);
  EXPECT_THROW(VoidFraction(grid, 0.5 * widest_cell(grid)), InputError);
  EXPECT_THROW(VoidFraction(grid, 0.03), InputError);
  EXPECT_THROW(VoidFraction(grid, widest_cell(grid), 1.5), InputError);
}

// The kernel's transpose (kernel_mean): summed over the particles, V_p times the mean of a cell
// field over each particle's kernel is sum_c (1 - eps_c) V_c f_c, to rounding, next to walls and
// across periodic sides, on every number of ranks: the identity that makes a pressure-gradient
// force taken through the kernel conservative against the gas's -eps grad p
// (coupling/kernel_pressure_gradient.hpp).
TEST(VoidFraction, KernelMeanIsTheTransposeOfTheSpread) {
  ScatteredField scattered;
  auto& [grid, field, scatter] = scattered;
  ASSERT_EQ(field.clamped(), 0);  // a held cell breaks the identity
  PetscVecHandle f;
  PETSC_CHECK(DMCreateGlobalVector(grid.dm(), f.out()));
  {
    flow::OwnedField values(grid.dm(), f);
    const flow::IndexRange& o = grid.owned();
    for (int k = o.begin[2]; k < o.end[2]; ++k)
      for (int j = o.begin[1]; j < o.end[1]; ++j)
        for (int i = o.begin[0]; i < o.end[0]; ++i)
          values(i, j, k) = 1 + std::sin(0.7 * i + 1.3 * j) * std::cos(0.9 * k) + 0.1 * j;
  }
  const flow::LocalField ghosted(grid.dm(), f);
  double sums[2] = {0, 0};  // over the particles; over the cells
  scatter.for_each(grid, false, [&](const dem::ParticleType& t, const Vec3& x, const Quat& q) {
    sums[0] += t.mass / t.density * field.kernel_mean(t, x, q, ghosted);
  });
  {
    const flow::OwnedField solid(grid.dm(), field.solid_fraction());
    const flow::OwnedField values(grid.dm(), f);
    const flow::IndexRange& o = grid.owned();
    for (int k = o.begin[2]; k < o.end[2]; ++k)
      for (int j = o.begin[1]; j < o.end[1]; ++j)
        for (int i = o.begin[0]; i < o.end[0]; ++i)
          sums[1] += solid(i, j, k) * values(i, j, k) * grid.axis(0).width(i) *
                     grid.axis(1).width(j) * grid.axis(2).width(k);
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  std::printf("sum V_p <f>_p %.15e, sum (1 - eps) V f %.15e (%.1e)\n", sums[0], sums[1],
              sums[0] / sums[1] - 1);
  EXPECT_NEAR(sums[0], sums[1], 1e-13 * std::abs(sums[1]));
}

TEST(VoidFraction, SameFieldOnEveryNumberOfRanks) {
  const auto grid = bed_grid(MPI_COMM_WORLD);
  const auto alone = bed_grid(MPI_COMM_SELF);  // the whole bed on this rank
  VoidFraction field(grid, widest_cell(grid)), reference(alone, widest_cell(alone));
  Scatter scatter;
  scatter.add_to(field, grid);
  scatter.add_to(reference, alone, true);
  field.assemble();
  reference.assemble();
  const flow::OwnedField a(grid.dm(), field.solid_fraction());
  const flow::OwnedField b(alone.dm(), reference.solid_fraction());
  const flow::IndexRange& o = grid.owned();
  double worst = 0;
  for (int k = o.begin[2]; k < o.end[2]; ++k)
    for (int j = o.begin[1]; j < o.end[1]; ++j)
      for (int i = o.begin[0]; i < o.end[0]; ++i)
        worst = std::max(worst, std::abs(a(i, j, k) - b(i, j, k)));
  EXPECT_LT(worst, 1e-15);
}

}  // namespace
}  // namespace shapeflow::coupling
