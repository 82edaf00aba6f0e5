// The flow solver gives the same fields on 1 and on 2 MPI ranks, to the solver tolerance: each
// rank also runs the case alone (PETSC_COMM_SELF), and rank 0 compares the gathered parallel
// fields with its own.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>
#include <cstdio>

#include "flow_fixtures.hpp"

namespace shapeflow::flow {
namespace {

// The whole field in natural (i fastest) order, on rank 0 of the grid's communicator.
std::vector<double> gathered(const StaggeredGrid& grid, Vec field) {
  PetscVecHandle natural, all;
  PETSC_CHECK(DMDACreateNaturalVector(grid.dm(), natural.out()));
  PETSC_CHECK(DMDAGlobalToNaturalBegin(grid.dm(), field, INSERT_VALUES, natural));
  PETSC_CHECK(DMDAGlobalToNaturalEnd(grid.dm(), field, INSERT_VALUES, natural));
  VecScatter to_zero;
  PETSC_CHECK(VecScatterCreateToZero(natural, &to_zero, all.out()));
  PETSC_CHECK(VecScatterBegin(to_zero, natural, all, INSERT_VALUES, SCATTER_FORWARD));
  PETSC_CHECK(VecScatterEnd(to_zero, natural, all, INSERT_VALUES, SCATTER_FORWARD));
  PETSC_CHECK(VecScatterDestroy(&to_zero));
  PetscInt n;
  PETSC_CHECK(VecGetLocalSize(all, &n));
  const PetscScalar* values;
  PETSC_CHECK(VecGetArrayRead(all, &values));
  std::vector<double> out(values, values + n);
  PETSC_CHECK(VecRestoreArrayRead(all, &values));
  return out;
}

using GridMaker = StaggeredGrid (*)(MPI_Comm);

// Largest difference between the parallel and the serial run over all velocity components and
// the pressure, relative to the largest value; on rank 0 (0 elsewhere).
double largest_difference(GridMaker make, const FlowSettings& settings,
                          const std::function<Vec3(const Vec3&)>& initial, int steps) {
  auto run = [&](const StaggeredGrid& grid) {
    NavierStokes flow(grid, settings);
    flow.set_velocity(initial);
    for (int s = 0; s < steps; ++s) flow.step();
    std::vector<std::vector<double>> fields;
    for (int c = 0; c < 3; ++c) fields.push_back(gathered(grid, flow.velocity(c)));
    fields.push_back(gathered(grid, flow.pressure_field()));
    // The pressure is defined up to a constant: compare it about its mean.
    for (auto* f : {&fields[3]}) {
      double mean = 0;
      for (double v : *f) mean += v / double(f->size());
      for (double& v : *f) v -= mean;
    }
    return fields;
  };
  const StaggeredGrid parallel_grid = make(PETSC_COMM_WORLD);
  const auto parallel = run(parallel_grid);
  const StaggeredGrid serial_grid = make(PETSC_COMM_SELF);
  const auto serial = run(serial_grid);
  if (Runtime::rank() != 0) return 0;
  double largest = 0, scale = 0;
  for (std::size_t f = 0; f < serial.size(); ++f)
    for (std::size_t i = 0; i < serial[f].size(); ++i) {
      largest = std::max(largest, std::abs(parallel[f][i] - serial[f][i]));
      scale = std::max(scale, std::abs(serial[f][i]));
    }
  return largest / scale;
}

class FlowMpiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(Runtime::size(), 2) << "run under mpirun -n 2";
    PetscOptionsSetValue(nullptr, "-poisson_ksp_rtol", "1e-11");
    PetscOptionsSetValue(nullptr, "-velocity_ksp_rtol", "1e-11");
  }
};

TEST_F(FlowMpiTest, TaylorGreenIsTheSameOnOneAndTwoRanks) {
  const test::TaylorGreen tg{0.1};
  const double d = largest_difference([](MPI_Comm comm) { return test::periodic_box(comm, 24, 6); },
                                      {.viscosity = tg.nu, .time_step = 0.1},
                                      [&](const Vec3& x) { return tg.velocity(x, 0); }, 10);
  if (Runtime::rank() == 0) std::printf("Taylor-Green, 1 vs 2 ranks: largest difference %.2e\n", d);
  EXPECT_LT(d, 1e-9);
}

// Walls split between the ranks, a flow still developing, and a three-dimensional disturbance so
// that every component and every boundary treatment takes part.
TEST_F(FlowMpiTest, DisturbedChannelIsTheSameOnOneAndTwoRanks) {
  const double d = largest_difference(
      [](MPI_Comm comm) {
        Boundaries b = Boundaries::all_periodic();
        b.side[1][0] = BoundaryCondition::wall();
        b.side[1][1] = BoundaryCondition::wall(Vec3(0.1, 0, 0));
        b.side[2][0] = BoundaryCondition::slip();
        b.side[2][1] = BoundaryCondition::slip();
        return StaggeredGrid(comm,
                             {Axis::uniform(0, 2, 12, true),
                              Axis::stretched(0, 1, 0.2, 0.8, 0.1, 1.2), Axis::uniform(0, 1, 8)},
                             b);
      },
      {.viscosity = 0.01, .time_step = 0.05, .body_force = Vec3(1e-3, 0, 0)},
      [](const Vec3& x) {
        return Vec3(0.1 * std::sin(pi * x.x()) * std::sin(pi * x.y()), 0.05 * std::cos(pi * x.z()),
                    0.05 * std::sin(pi * x.y()));
      },
      10);
  if (Runtime::rank() == 0) std::printf("channel, 1 vs 2 ranks: largest difference %.2e\n", d);
  EXPECT_LT(d, 1e-9);
}

// The LES: the sub-grid stress and the walls' friction velocities (collective) in a disturbed
// channel.
TEST_F(FlowMpiTest, LesChannelIsTheSameOnOneAndTwoRanks) {
  FlowSettings settings{.viscosity = 0.002, .time_step = 0.02, .body_force = Vec3(2e-3, 0, 0)};
  settings.subgrid.model = "smagorinsky";
  const double d = largest_difference(
      [](MPI_Comm comm) {
        Boundaries b = Boundaries::all_periodic();
        b.side[1][0] = b.side[1][1] = BoundaryCondition::wall();
        return StaggeredGrid(
            comm,
            {Axis::uniform(0, 2, 12, true), Axis::stretched(0, 1, 0.2, 0.8, 0.1, 1.2),
             Axis::uniform(0, 1, 8, true)},
            b);
      },
      settings,
      [](const Vec3& x) {
        return Vec3(4 * x.y() * (1 - x.y()) + 0.2 * std::sin(pi * x.x()) * std::sin(pi * x.y()),
                    0.05 * std::sin(pi * x.y()) * std::cos(2 * pi * x.z()),
                    0.05 * std::sin(pi * x.y()) * std::sin(pi * x.x()));
      },
      10);
  if (Runtime::rank() == 0) std::printf("LES channel, 1 vs 2 ranks: largest difference %.2e\n", d);
  EXPECT_LT(d, 1e-9);
}

// An inflow profile and a convective outflow (whose mass correction and boundary update are
// collective), with the outflow plane on one rank only.
TEST_F(FlowMpiTest, InflowOutflowChannelIsTheSameOnOneAndTwoRanks) {
  const double d = largest_difference(
      [](MPI_Comm comm) {
        Boundaries b = Boundaries::all_periodic();
        b.side[0][0] = BoundaryCondition::inflow(
            [](const Vec3& x) { return Vec3(6 * 0.3 * x.y() * (1 - x.y()), 0, 0); });
        b.side[0][1] = BoundaryCondition::outflow(Vec3(0.3, 0, 0));
        b.side[1][0] = BoundaryCondition::wall();
        b.side[1][1] = BoundaryCondition::wall();
        return StaggeredGrid(
            comm,
            {Axis::uniform(0, 3, 24), Axis::uniform(0, 1, 10), Axis::uniform(0, 0.5, 4, true)}, b);
      },
      {.viscosity = 0.05, .time_step = 0.1},
      [](const Vec3& x) { return Vec3(0.1 * std::sin(pi * x.y()), 0.02 * std::sin(2 * x.x()), 0); },
      15);
  if (Runtime::rank() == 0)
    std::printf("inflow-outflow channel, 1 vs 2 ranks: largest difference %.2e\n", d);
  EXPECT_LT(d, 1e-9);
}

}  // namespace
}  // namespace shapeflow::flow
