// Field snapshots: the velocity at the cell centres, the pressure and the vorticity written by
// NavierStokes::write_fields, read back from the HDF5 file, against the Taylor-Green field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/io/hdf5_file.hpp"
#include "tests/flow/flow_fixtures.hpp"

namespace shapeflow::flow {
namespace {

struct Errors {
  double velocity = 0, pressure = 0, vorticity = 0;
};

// The largest errors of the snapshot of u = sin x cos y, v = -cos x sin y (vorticity
// 2 sin x sin y along z), p = cos x, on an n x n x 4 periodic box, rank count as run.
Errors snapshot_errors(int n) {
  const StaggeredGrid grid = test::periodic_box(PETSC_COMM_WORLD, n);
  NavierStokes solver(grid, {.viscosity = 0.1, .time_step = 0.01});
  const test::TaylorGreen tg{0.1};
  solver.set_velocity([&](const Vec3& x) { return tg.velocity(x, 0); });
  solver.set_pressure([](const Vec3& x) { return std::cos(x.x()); });
  const auto file =
      std::filesystem::temp_directory_path() /
      ("shapeflow_fields_" + std::to_string(n) + "_" + std::to_string(Runtime::size()) + ".h5");
  solver.write_fields(file);
  Errors e;
  if (Runtime::rank() != 0) return e;
  const Hdf5Dataset u = read_hdf5_dataset(file, "/velocity");
  const Hdf5Dataset p = read_hdf5_dataset(file, "/pressure");
  const Hdf5Dataset w = read_hdf5_dataset(file, "/vorticity");
  EXPECT_EQ(u.dims.size(), 4u);
  EXPECT_EQ(u.dims[0], 4u);
  EXPECT_EQ(u.dims[2], hsize_t(n));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(file).replace_extension(".xmf")));
  std::size_t cell = 0;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++cell) {
        const Vec3 x(grid.axis(0).centre(i), grid.axis(1).centre(j), grid.axis(2).centre(k));
        const Vec3 exact = tg.velocity(x, 0);
        for (int c = 0; c < 3; ++c)
          e.velocity = std::max(e.velocity, std::abs(u.values[3 * cell + c] - exact(c)));
        e.pressure = std::max(e.pressure, std::abs(p.values[cell] - std::cos(x.x())));
        const double wz = 2 * std::sin(x.x()) * std::sin(x.y());
        e.vorticity = std::max(e.vorticity, std::abs(w.values[3 * cell + 2] - wz));
        e.vorticity = std::max(e.vorticity, std::abs(w.values[3 * cell + 0]));
        e.vorticity = std::max(e.vorticity, std::abs(w.values[3 * cell + 1]));
      }
  std::filesystem::remove(file);
  std::filesystem::remove(std::filesystem::path(file).replace_extension(".xmf"));
  return e;
}

// Averaging two faces and differencing two centres are both second order: the errors fall
// fourfold as h halves (observed order within 0.1 of 2); the pressure is stored where it lives.
TEST(FieldOutput, CentredVelocityAndVorticityConvergeAtSecondOrder) {
  const Errors coarse = snapshot_errors(16), fine = snapshot_errors(32);
  if (Runtime::rank() != 0) return;
  EXPECT_NEAR(std::log2(coarse.velocity / fine.velocity), 2.0, 0.1);
  EXPECT_NEAR(std::log2(coarse.vorticity / fine.vorticity), 2.0, 0.1);
  // The mean of sin at x -+ h/2 is sin(x) cos(h/2): an error of at most 1 - cos(h/2) ~ h^2/8.
  const double h = 2 * pi / 32;
  EXPECT_LT(fine.velocity, 1.01 * (1 - std::cos(h / 2)));
  EXPECT_LT(coarse.pressure, 1e-14);
  std::printf("centred velocity error %.3g -> %.3g, vorticity %.3g -> %.3g (n = 16 -> 32)\n",
              coarse.velocity, fine.velocity, coarse.vorticity, fine.vorticity);
}

}  // namespace
}  // namespace shapeflow::flow
