#pragma once
// Two-way coupling's fluid side: each particle's hydrodynamic force, with the opposite sign, spread
// to the velocity unknowns with the interpolation's own weights (the adjoint of interpolating the
// velocity, so the work the particles do on the fluid equals the fluid's on them), as an
// acceleration of the fluid in each unknown's control volume:
//   a_c(node) = - sum_p w_p,c(node) F_p,c / (rho_f V_c(node)).
// Weights that fall on a prescribed value (a boundary face, a wall ghost) go to the nearest
// unknown, so that the total momentum given to the fluid is -sum_p F_p to rounding (Newton's third
// law). Contributions to ghost unknowns reach their owners in assemble().
#include <array>

#include "core/math.hpp"
#include "core/runtime/petsc_handles.hpp"
#include "coupling/interpolation/interpolation.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow::coupling {

class MomentumSource {
 public:
  MomentumSource(const flow::StaggeredGrid& grid, double fluid_density);
  ~MomentumSource();
  MomentumSource(const MomentumSource&) = delete;
  MomentumSource& operator=(const MomentumSource&) = delete;

  // Starts a new step: every source zero.
  void clear();
  // The force `on_particle` the fluid exerts on a particle at x (of this rank's cells).
  void add_reaction(const Interpolation& scheme, const Vec3& x, const Vec3& on_particle);
  // Sums the contributions held as ghosts into their owners. Collective.
  void assemble();
  // The acceleration of component c's unknowns (after assemble()).
  Vec acceleration(int c) const { return global_[std::size_t(c)]; }
  // sum over the unknowns of rho_f a V: the momentum rate given to the fluid. Collective.
  Vec3 total_force() const;

 private:
  const flow::StaggeredGrid& grid_;
  double density_;
  std::array<Vec, 3> local_{}, global_{};
  std::array<PetscScalar***, 3> array_{};
};

}  // namespace shapeflow::coupling
