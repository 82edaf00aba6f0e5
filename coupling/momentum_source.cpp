#include "coupling/momentum_source.hpp"

#include <algorithm>

namespace shapeflow::coupling {

MomentumSource::MomentumSource(const flow::StaggeredGrid& grid, double fluid_density)
    : grid_(grid), density_(fluid_density) {
  for (int c = 0; c < 3; ++c) {
    PETSC_CHECK(DMCreateLocalVector(grid.dm(), &local_[std::size_t(c)]));
    PETSC_CHECK(DMCreateGlobalVector(grid.dm(), &global_[std::size_t(c)]));
  }
  clear();
}

MomentumSource::~MomentumSource() {
  for (int c = 0; c < 3; ++c) {
    if (array_[std::size_t(c)])
      DMDAVecRestoreArray(grid_.dm(), local_[std::size_t(c)], &array_[std::size_t(c)]);
    VecDestroy(&local_[std::size_t(c)]);
    VecDestroy(&global_[std::size_t(c)]);
  }
}

void MomentumSource::clear() {
  for (int c = 0; c < 3; ++c) {
    const auto k = std::size_t(c);
    if (array_[k]) PETSC_CHECK(DMDAVecRestoreArray(grid_.dm(), local_[k], &array_[k]));
    PETSC_CHECK(VecSet(local_[k], 0.0));
    PETSC_CHECK(VecSet(global_[k], 0.0));
    PETSC_CHECK(DMDAVecGetArray(grid_.dm(), local_[k], &array_[k]));
  }
}

void MomentumSource::add_reaction(const Interpolation& scheme, const Vec3& x,
                                  const Vec3& on_particle) {
  for (int c = 0; c < 3; ++c) {
    const Stencil s = scheme.stencil(grid_, c, x);
    s.for_each([&](int i, int j, int k, double w) {
      std::array<int, 3> at{i, j, k};
      for (int d = 0; d < 3; ++d)
        if (!grid_.periodic(d))  // onto the nearest unknown: faces 1 .. n-1, centres 0 .. n-1
          at[d] = std::clamp(at[d], c == d ? 1 : 0, grid_.cells(d) - 1);
      double volume = 1;
      for (int d = 0; d < 3; ++d) volume *= grid_.control_width(c, d, at[d]);
      array_[std::size_t(c)][at[2]][at[1]][at[0]] -= w * on_particle(c) / (density_ * volume);
    });
  }
}

void MomentumSource::assemble() {
  for (int c = 0; c < 3; ++c) {
    const auto k = std::size_t(c);
    PETSC_CHECK(DMDAVecRestoreArray(grid_.dm(), local_[k], &array_[k]));
    array_[k] = nullptr;
    PETSC_CHECK(VecSet(global_[k], 0.0));
    PETSC_CHECK(DMLocalToGlobalBegin(grid_.dm(), local_[k], ADD_VALUES, global_[k]));
    PETSC_CHECK(DMLocalToGlobalEnd(grid_.dm(), local_[k], ADD_VALUES, global_[k]));
  }
}

Vec3 MomentumSource::total_force() const {
  Vec3 total = Vec3::Zero();
  const flow::IndexRange& o = grid_.owned();
  for (int c = 0; c < 3; ++c) {
    PetscScalar*** a;
    PETSC_CHECK(DMDAVecGetArrayRead(grid_.dm(), global_[std::size_t(c)], &a));
    for (int k = o.begin[2]; k < o.end[2]; ++k)
      for (int j = o.begin[1]; j < o.end[1]; ++j)
        for (int i = o.begin[0]; i < o.end[0]; ++i)
          total(c) += density_ * a[k][j][i] * grid_.control_width(c, 0, i) *
                      grid_.control_width(c, 1, j) * grid_.control_width(c, 2, k);
    PETSC_CHECK(DMDAVecRestoreArrayRead(grid_.dm(), global_[std::size_t(c)], &a));
  }
  MPI_Allreduce(MPI_IN_PLACE, total.data(), 3, MPI_DOUBLE, MPI_SUM, grid_.comm());
  return total;
}

}  // namespace shapeflow::coupling
