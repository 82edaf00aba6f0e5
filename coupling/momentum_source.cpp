#include "coupling/momentum_source.hpp"

#include <algorithm>

#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"

namespace shapeflow::coupling {

MomentumSource::MomentumSource(const flow::StaggeredGrid& grid, double fluid_density)
    : grid_(grid), density_(fluid_density) {
  for (auto& quantity : field_)
    for (Spread& s : quantity) {
      PETSC_CHECK(DMCreateLocalVector(grid.dm(), &s.local));
      PETSC_CHECK(DMCreateGlobalVector(grid.dm(), &s.global));
    }
  has_implicit_drag_ = true;  // so that clear() zeroes every quantity once
  clear();
}

MomentumSource::~MomentumSource() {
  for (auto& quantity : field_)
    for (Spread& s : quantity) {
      if (s.array) DMDAVecRestoreArray(grid_.dm(), s.local, &s.array);
      VecDestroy(&s.local);
      VecDestroy(&s.global);
    }
}

// The drag's rate and target are zeroed and summed only where some rank used them since the last
// clear (a dilute two-way run never does: two of the three quantities cost nothing there).
void MomentumSource::clear() {
  for (std::size_t q = 0; q < field_.size(); ++q)
    for (Spread& s : field_[q]) {
      if (s.array) PETSC_CHECK(DMDAVecRestoreArray(grid_.dm(), s.local, &s.array));
      if (q == reaction || has_implicit_drag_) {
        PETSC_CHECK(VecSet(s.local, 0.0));
        PETSC_CHECK(VecSet(s.global, 0.0));
      }
      PETSC_CHECK(DMDAVecGetArray(grid_.dm(), s.local, &s.array));
    }
  has_implicit_drag_ = false;
  voidage_ = nullptr;
}

void MomentumSource::spread(const Interpolation& scheme, int c, const Vec3& x, Quantity q,
                            double value) {
  PetscScalar*** a = field_[std::size_t(q)][std::size_t(c)].array;
  const Stencil s = scheme.stencil(grid_, c, x);
  s.for_each([&](int i, int j, int k, double w) {
    std::array<int, 3> at{i, j, k};
    for (int d = 0; d < 3; ++d)
      if (!grid_.periodic(d))  // onto the nearest unknown: faces 1 .. n-1, centres 0 .. n-1
        at[d] = std::clamp(at[d], c == d ? 1 : 0, grid_.cells(d) - 1);
    double volume = 1;
    for (int d = 0; d < 3; ++d) volume *= grid_.control_width(c, d, at[d]);
    a[at[2]][at[1]][at[0]] += w * value / (density_ * volume);
  });
}

void MomentumSource::add_reaction(const Interpolation& scheme, const Vec3& x,
                                  const Vec3& on_particle) {
  for (int c = 0; c < 3; ++c) spread(scheme, c, x, reaction, -on_particle(c));
}

void MomentumSource::add_implicit_drag(const Interpolation& scheme, const Vec3& x, double beta,
                                       const Vec3& velocity) {
  for (int c = 0; c < 3; ++c) {
    spread(scheme, c, x, rate, beta);
    spread(scheme, c, x, target, beta * velocity(c));
  }
  has_implicit_drag_ = true;
}

void MomentumSource::assemble(Vec voidage) {
  int any_drag = has_implicit_drag_;
  MPI_Allreduce(MPI_IN_PLACE, &any_drag, 1, MPI_INT, MPI_MAX, grid_.comm());
  has_implicit_drag_ = any_drag;
  for (std::size_t q = 0; q < field_.size(); ++q)
    for (Spread& s : field_[q]) {
      PETSC_CHECK(DMDAVecRestoreArray(grid_.dm(), s.local, &s.array));
      s.array = nullptr;
      if (q != reaction && !has_implicit_drag_) continue;
      PETSC_CHECK(VecSet(s.global, 0.0));
      PETSC_CHECK(DMLocalToGlobalBegin(grid_.dm(), s.local, ADD_VALUES, s.global));
      PETSC_CHECK(DMLocalToGlobalEnd(grid_.dm(), s.local, ADD_VALUES, s.global));
    }
  voidage_ = voidage;
  if (!voidage) return;
  const flow::LocalField eps(grid_.dm(), voidage);
  for (std::size_t q = 0; q < field_.size(); ++q)
    for (int c = 0; c < 3; ++c) {
      if (q != reaction && !has_implicit_drag_) continue;
      flow::OwnedField a(grid_.dm(), field_[q][std::size_t(c)].global);
      flow::for_owned(grid_, [&](const std::array<int, 3>& n) {
        if (grid_.boundary_face(c, n[c])) return;  // prescribed: no source lands there
        a(n[0], n[1], n[2]) /= 0.5 * (eps.at(n) + eps.at(flow::shifted(n, c, -1)));
      });
    }
}

void MomentumSource::relax(int c, Vec velocity, double dt) const {
  if (!has_implicit_drag_) return;
  flow::OwnedField u(grid_.dm(), velocity);
  const flow::OwnedField r(grid_.dm(), field_[rate][std::size_t(c)].global),
      rv(grid_.dm(), field_[target][std::size_t(c)].global);
  flow::for_owned(grid_, [&](const std::array<int, 3>& n) {
    const double R = r(n[0], n[1], n[2]);
    u(n[0], n[1], n[2]) = (u(n[0], n[1], n[2]) + dt * rv(n[0], n[1], n[2])) / (1 + dt * R);
  });
}

Vec3 MomentumSource::total_force() const {
  Vec3 total = Vec3::Zero();
  std::unique_ptr<flow::LocalField> eps;
  if (voidage_) eps = std::make_unique<flow::LocalField>(grid_.dm(), voidage_);
  for (int c = 0; c < 3; ++c) {
    const flow::OwnedField a(grid_.dm(), field_[reaction][std::size_t(c)].global);
    flow::for_owned(grid_, [&](const std::array<int, 3>& n) {
      double volume = density_;
      for (int d = 0; d < 3; ++d) volume *= grid_.control_width(c, d, n[d]);
      if (eps && !grid_.boundary_face(c, n[c]))
        volume *= 0.5 * (eps->at(n) + eps->at(flow::shifted(n, c, -1)));
      total(c) += a(n[0], n[1], n[2]) * volume;
    });
  }
  MPI_Allreduce(MPI_IN_PLACE, total.data(), 3, MPI_DOUBLE, MPI_SUM, grid_.comm());
  return total;
}

}  // namespace shapeflow::coupling
