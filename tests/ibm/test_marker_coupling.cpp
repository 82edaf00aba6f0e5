// Interpolation and spreading on the staggered grid: a linear field is interpolated exactly (the
// kernels' unit mass and zero first moment), and spreading conserves the total force and its
// first moment (the torque) to rounding (Peskin 2002, sec. 6).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <random>

#include "flow/field_access.hpp"
#include "ibm/marker_coupling.hpp"

namespace shapeflow::ibm {
namespace {

flow::StaggeredGrid box(MPI_Comm comm) {
  flow::Boundaries b;  // walls all round
  return flow::StaggeredGrid(
      comm,
      {flow::Axis::uniform(0, 1, 20), flow::Axis::uniform(0, 1, 16), flow::Axis::uniform(0, 1, 18)},
      b, 2);
}

std::vector<Vec3> markers_inside(int count) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> u(0.3, 0.7);
  std::vector<Vec3> x;
  for (int i = 0; i < count; ++i) x.push_back(Vec3(u(random), u(random), u(random)));
  return x;
}

TEST(MarkerCoupling, InterpolatesLinearFieldsExactly) {
  const flow::StaggeredGrid grid = box(PETSC_COMM_WORLD);
  for (const auto& name : delta_kernel_names()) {
    const auto kernel = make_delta_kernel(name);
    MarkerCoupling coupling(grid, *kernel);
    const auto markers = markers_inside(50);
    PetscVecHandle field;
    PETSC_CHECK(DMCreateGlobalVector(grid.dm(), field.out()));
    auto linear = [](int c, const Vec3& x) {
      return 0.3 + c + 2 * x.x() - 1.5 * x.y() + 0.7 * x.z();
    };
    for (int c = 0; c < 3; ++c) {
      {
        flow::OwnedField f(grid.dm(), field);
        const auto& o = grid.owned();
        for (int k = o.begin[2]; k < o.end[2]; ++k)
          for (int j = o.begin[1]; j < o.end[1]; ++j)
            for (int i = o.begin[0]; i < o.end[0]; ++i)
              f(i, j, k) = linear(c, grid.position(c, i, j, k));
      }
      coupling.locate(c, markers);
      const auto u = coupling.interpolate(c, field);
      for (std::size_t l = 0; l < markers.size(); ++l)
        EXPECT_NEAR(u[l], linear(c, markers[l]), 1e-12) << name << " component " << c;
    }
  }
}

TEST(MarkerCoupling, SpreadingConservesForceAndTorque) {
  const flow::StaggeredGrid grid = box(PETSC_COMM_WORLD);
  for (const auto& name : delta_kernel_names()) {
    const auto kernel = make_delta_kernel(name);
    MarkerCoupling coupling(grid, *kernel);
    const auto markers = markers_inside(40);
    std::vector<double> amount;
    for (std::size_t l = 0; l < markers.size(); ++l) amount.push_back(std::sin(1.0 + l));
    for (int c = 0; c < 3; ++c) {
      PetscVecHandle field;
      PETSC_CHECK(DMCreateGlobalVector(grid.dm(), field.out()));
      PETSC_CHECK(VecSet(field, 0.0));
      coupling.locate(c, markers);
      coupling.spread(c, amount, field);
      double local[4] = {0, 0, 0, 0}, total[4];
      {
        flow::OwnedField f(grid.dm(), field);
        const auto& o = grid.owned();
        for (int k = o.begin[2]; k < o.end[2]; ++k)
          for (int j = o.begin[1]; j < o.end[1]; ++j)
            for (int i = o.begin[0]; i < o.end[0]; ++i) {
              const int n[3] = {i, j, k};
              double volume = 1;
              for (int d = 0; d < 3; ++d) volume *= grid.control_width(c, d, n[d]);
              local[0] += f(i, j, k) * volume;
              const Vec3 x = grid.position(c, i, j, k);
              for (int d = 0; d < 3; ++d) local[1 + d] += x(d) * f(i, j, k) * volume;
            }
      }
      MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, grid.comm());
      double sum = 0;
      Vec3 moment = Vec3::Zero();
      for (std::size_t l = 0; l < markers.size(); ++l) {
        sum += amount[l];
        moment += markers[l] * amount[l];
      }
      EXPECT_NEAR(total[0], sum, 1e-12) << name;
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(total[1 + d], moment(d), 1e-12) << name;
    }
  }
}

}  // namespace
}  // namespace shapeflow::ibm
