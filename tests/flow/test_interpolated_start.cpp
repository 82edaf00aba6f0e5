// A warm start from a checkpoint of another grid (flow/interpolated_start.cpp): the Taylor-Green
// field of a coarse periodic box, interpolated to a finer non-uniform one, is second-order
// accurate in the coarse grid's spacing (the trilinear interpolant's error is h^2/8 |f''|); a
// checkpoint of the same grid is still read as it is; checkpoints of other periods are refused.
// Runs on 1 and on 2 ranks (the file is written and read by every rank's part).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "core/io/hdf5_file.hpp"
#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"
#include "tests/flow/flow_fixtures.hpp"

namespace shapeflow::flow {
namespace {

const test::TaylorGreen taylor_green{0.1};

// The periodic box [0, 2 pi]^2 x [0, 1], x and y either uniform or (`wavy`) with faces moved by
// up to 5% of the box along a sine, so that no node of one grid sits on a node of the other.
StaggeredGrid box(int n, bool wavy, int nz = 4, double depth = 1.0) {
  std::vector<double> faces(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double s = double(i) / n;
    faces[i] = 2 * pi * (s + (wavy ? 0.05 * std::sin(2 * pi * s) : 0.0));
  }
  return StaggeredGrid(PETSC_COMM_WORLD,
                       {Axis(faces, true), Axis(faces, true), Axis::uniform(0, depth, nz, true)},
                       Boundaries::all_periodic());
}

std::filesystem::path checkpoint_of(const StaggeredGrid& grid, const std::string& name) {
  NavierStokes flow(grid, {.viscosity = taylor_green.nu, .time_step = 0.01});
  flow.set_velocity([](const Vec3& x) { return taylor_green.velocity(x, 0); });
  flow.set_pressure([](const Vec3& x) { return taylor_green.pressure(x, 0); });
  const auto file =
      std::filesystem::temp_directory_path() /
      ("shapeflow_interpolated_" + name + "_" + std::to_string(Runtime::size()) + ".h5");
  Hdf5Writer h5(file, grid.comm());
  flow.write_state(h5);
  h5.close();
  return file;
}

double largest_pressure_error(const NavierStokes& flow) {
  const StaggeredGrid& grid = flow.grid();
  OwnedField p(grid.dm(), flow.pressure_field());
  double local = 0;
  for_owned(grid, [&](const std::array<int, 3>& n) {
    const Vec3 x = grid.position(pressure, n[0], n[1], n[2]);
    local = std::max(local, std::abs(p(n[0], n[1], n[2]) - taylor_green.pressure(x, 0)));
  });
  double all;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_MAX, grid.comm());
  return all;
}

struct StartErrors {
  double velocity, pressure;
};

// The errors of a 40 x 40 wavy grid started from the Taylor-Green field of an n x n box.
StartErrors interpolated_from(int n) {
  const auto file = checkpoint_of(box(n, false), "uniform" + std::to_string(n));
  const StaggeredGrid fine = box(40, true, 6);
  NavierStokes flow(fine, {.viscosity = taylor_green.nu, .time_step = 0.01});
  flow.start_from(file);
  EXPECT_EQ(flow.time(), 0.0);
  EXPECT_EQ(flow.step_count(), 0);
  return {flow.largest_error([](const Vec3& x) { return taylor_green.velocity(x, 0); }),
          largest_pressure_error(flow)};
}

TEST(InterpolatedStart, TaylorGreenFromACoarserGridIsSecondOrderAccurate) {
  const StartErrors coarse = interpolated_from(16), finer = interpolated_from(32);
  const double velocity_order = std::log2(coarse.velocity / finer.velocity);
  const double pressure_order = std::log2(coarse.pressure / finer.pressure);
  std::printf(
      "interpolated start: velocity error %.3e -> %.3e (order %.2f), pressure %.3e -> "
      "%.3e (order %.2f)\n",
      coarse.velocity, finer.velocity, velocity_order, coarse.pressure, finer.pressure,
      pressure_order);
  // The interpolant's bound (h^2/8) (|f_xx| + |f_yy|), with |f_xx|, |f_yy| <= 1 for u and for p.
  const double h = 2 * pi / 16;
  EXPECT_LT(coarse.velocity, h * h / 4);
  EXPECT_LT(coarse.pressure, h * h / 4);
  EXPECT_NEAR(velocity_order, 2.0, 0.2);
  EXPECT_NEAR(pressure_order, 2.0, 0.2);
}

// A checkpoint written before the faces were stored can start only a run on its own grid.
TEST(InterpolatedStart, AnOlderCheckpointOfAnotherGridIsRefused) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("shapeflow_interpolated_old_" + std::to_string(Runtime::size()) + ".h5");
  {
    Hdf5Writer h5(file, PETSC_COMM_WORLD);
    for (int d = 0; d < 3; ++d) h5.attribute("cells_" + std::to_string(d), 16.0);
    h5.close();
  }
  const StaggeredGrid grid = box(20, false);  // NavierStokes keeps a reference to its grid
  NavierStokes flow(grid, {.viscosity = 0.1, .time_step = 0.01});
  try {
    flow.start_from(file);
    ADD_FAILURE() << "a checkpoint without faces was interpolated";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("16 x 16 x 16 cells, this case's 20 x 20 x 4"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("predates the cell faces"), std::string::npos);
  }
}

TEST(InterpolatedStart, RefusesAnotherPeriodOrPeriodicity) {
  const auto file = checkpoint_of(box(16, false), "periods");
  const StaggeredGrid deeper_box = box(20, false, 4, 2.0);
  NavierStokes deeper(deeper_box, {.viscosity = 0.1, .time_step = 0.01});
  try {
    deeper.start_from(file);
    ADD_FAILURE() << "another period along z was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("period along z is 1, this case's 2"), std::string::npos)
        << e.what();
  }
  Boundaries walls = Boundaries::all_periodic();
  walls.side[1][0] = BoundaryCondition::wall();
  walls.side[1][1] = BoundaryCondition::wall();
  const StaggeredGrid channel(PETSC_COMM_WORLD,
                              {Axis::uniform(0, 2 * pi, 20, true), Axis::uniform(0, 2 * pi, 20),
                               Axis::uniform(0, 1, 4, true)},
                              walls);
  NavierStokes walled(channel, {.viscosity = 0.1, .time_step = 0.01});
  try {
    walled.start_from(file);
    ADD_FAILURE() << "a periodic checkpoint was accepted by a walled direction";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is periodic along y, this case's is not"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace shapeflow::flow
