#pragma once
// Two-way coupling's fluid side: each particle's hydrodynamic force, with the opposite sign, spread
// to the velocity unknowns with the interpolation's own weights (the adjoint of interpolating the
// velocity, so the work the particles do on the fluid equals the fluid's on them), as an
// acceleration of the fluid in each unknown's control volume:
//   a_c(node) = - sum_p w_p,c(node) F_p,c / (rho_f eps V_c(node)),
// eps = 1 in a dilute flow; in volume-averaged flow (model A of Zhou et al. 2010) the force acts on
// the fluid's share eps V of the control volume, eps on a face the mean of its two cells'.
// Weights that fall on a prescribed value (a boundary face, a wall ghost) go to the nearest
// unknown, so that the total momentum given to the fluid is -sum_p F_p to rounding (Newton's third
// law). Contributions to ghost unknowns reach their owners in assemble().
//
// Dense suspensions: a particle's drag beta (u - v) makes the fluid relax towards the particles'
// velocity at a rate sum_p w beta_p / (rho_f eps V), which in a packed bed is far faster than any
// fluid time step. Its semi-implicit part is spread as that rate R and a target R v, and applied
// by relax() at the end of the fluid's predictor, implicitly (backward Euler):
//   u <- (u + dt R v) / (1 + dt R),
// stable at any time step, and exact for the steady state of a bed (the drag then balances the
// rest of the predictor at the new velocity).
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
  // The same with x's weights (Interpolation::component_weights) found already.
  void add_reaction(const ComponentWeights& weights, const Vec3& on_particle);
  // A drag beta (u - velocity) on a particle at x (beta in kg/s), the fluid's side implicit.
  void add_implicit_drag(const Interpolation& scheme, const Vec3& x, double beta,
                         const Vec3& velocity);
  void add_implicit_drag(const ComponentWeights& weights, double beta, const Vec3& velocity);
  // Sums the contributions held as ghosts into their owners; with a voidage (per cell, a global
  // vector), divides by eps on each face. Collective.
  void assemble(Vec voidage = nullptr);
  // The acceleration of component c's unknowns (after assemble()).
  Vec acceleration(int c) const { return field_[0][std::size_t(c)].global; }
  // The implicit drag on component c over a step dt: u <- (u + dt R v) / (1 + dt R).
  void relax(int c, Vec velocity, double dt) const;
  bool has_implicit_drag() const { return has_implicit_drag_; }
  // sum over the unknowns of rho_f eps a V: the momentum rate given to the fluid by the
  // reactions (not the implicit drag). Collective.
  Vec3 total_force() const;

 private:
  struct Spread {  // one accumulated quantity of one component
    Vec local = nullptr, global = nullptr;
    PetscScalar*** array = nullptr;  // of local, while adding
  };
  enum Quantity { reaction = 0, rate = 1, target = 2 };
  // Adds `value` w / (rho V) to the unknowns of component c's stencil s.
  void spread(const Stencil& s, int c, Quantity q, double value);
  // The first `quantities` of q, each with its value, from one pass over the stencil.
  void spread(const Stencil& s, int c, std::array<Quantity, 2> q, std::array<double, 2> value,
              int quantities);

  const flow::StaggeredGrid& grid_;
  double density_;
  std::array<std::array<Spread, 3>, 3> field_{};  // [quantity][component]
  Vec voidage_ = nullptr;                         // the last assemble()'s (not owned)
  bool has_implicit_drag_ = false;
};

}  // namespace shapeflow::coupling
