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

void MomentumSource::spread(const Stencil& s, int c, Quantity q, double value) {
  spread(s, c, {q, q}, {value, 0.0}, 1);
}

void MomentumSource::spread(const Stencil& s, int c, std::array<Quantity, 2> q,
                            std::array<double, 2> value, int quantities) {
  // Per direction the unknowns' indices, onto the nearest unknown beyond a non-periodic side
  // (faces 1 .. n-1, centres 0 .. n-1), and their control widths: looked up once, not per node.
  std::array<std::array<int, 3>, 3> at{};
  std::array<std::array<double, 3>, 3> width{};
  for (int d = 0; d < 3; ++d)
    for (int a = 0; a < s.count[d]; ++a) {
      int i = s.first[d] + a;
      if (!grid_.periodic(d)) i = std::clamp(i, c == d ? 1 : 0, grid_.cells(d) - 1);
      at[std::size_t(d)][std::size_t(a)] = i;
      width[std::size_t(d)][std::size_t(a)] = grid_.control_width(c, d, i);
    }
  PetscScalar*** field[2] = {field_[std::size_t(q[0])][std::size_t(c)].array,
                             field_[std::size_t(q[1])][std::size_t(c)].array};
  for (int k = 0; k < s.count[2]; ++k)
    for (int j = 0; j < s.count[1]; ++j)
      for (int i = 0; i < s.count[0]; ++i) {
        const double w =
            s.weight[0][std::size_t(i)] * s.weight[1][std::size_t(j)] * s.weight[2][std::size_t(k)];
        double volume = 1;
        volume *= width[0][std::size_t(i)];
        volume *= width[1][std::size_t(j)];
        volume *= width[2][std::size_t(k)];
        for (int n = 0; n < quantities; ++n)
          field[n][at[2][std::size_t(k)]][at[1][std::size_t(j)]][at[0][std::size_t(i)]] +=
              w * value[std::size_t(n)] / (density_ * volume);
      }
}

void MomentumSource::add_reaction(const Interpolation& scheme, const Vec3& x,
                                  const Vec3& on_particle) {
  add_reaction(scheme.component_weights(grid_, x), on_particle);
}

void MomentumSource::add_reaction(const ComponentWeights& w, const Vec3& on_particle) {
  for (int c = 0; c < 3; ++c)
    spread(Interpolation::combine(w[std::size_t(c)], -1), c, reaction, -on_particle(c));
}

void MomentumSource::add_implicit_drag(const Interpolation& scheme, const Vec3& x, double beta,
                                       const Vec3& velocity) {
  add_implicit_drag(scheme.component_weights(grid_, x), beta, velocity);
}

void MomentumSource::add_implicit_drag(const ComponentWeights& w, double beta,
                                       const Vec3& velocity) {
  for (int c = 0; c < 3; ++c) {
    spread(Interpolation::combine(w[std::size_t(c)], -1), c, {rate, target},
           {beta, beta * velocity(c)}, 2);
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
