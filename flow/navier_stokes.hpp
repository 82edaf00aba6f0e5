#pragma once
// Incompressible Navier-Stokes on the staggered grid by an incremental pressure-correction
// projection (Kim & Moin 1985; van Kan 1986), second order in time:
//   predict   (u* - u^n)/dt = -(3/2 N^n - 1/2 N^(n-1)) + nu/2 lap(u* + u^n) - grad p^n + f
//             (Adams-Bashforth 2 for convection, Crank-Nicolson for viscosity: one solve per
//             component, GMRES + Jacobi, or the direct solver of direct_solver.hpp where the
//             viscous number makes Jacobi slow),
//   project   lap(phi) = div(u*) / dt        (the direct solver where a direction is not
//                                             periodic, else CG + multigrid;
//                                             GMRES once CG breaks down: krylov_solve.hpp),
//   correct   u^(n+1) = u* - dt grad(phi),   p^(n+1) = p^n + phi.
// The first step takes N^(n-1) = N^n. Pressures are kinematic (p / rho). Solver settings come from
// the PETSc options database under the prefixes velocity_ and poisson_
// (e.g. -poisson_ksp_rtol 1e-10, -poisson_pc_hypre_type boomeramg).
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/runtime/petsc_handles.hpp"
#include "flow/krylov_solve.hpp"
#include "flow/les/subgrid_model.hpp"
#include "flow/les/subgrid_stress.hpp"
#include "flow/staggered_grid.hpp"

namespace shapeflow {
class Hdf5Writer;
}

namespace shapeflow::flow {

// dt nu sum_d 1/h_d^2 at the smallest cells: at most 1/4 for the explicit viscous term (AB2's
// stability limit); the case readers choose the viscous term by it before a solver exists.
double viscous_number(const StaggeredGrid& grid, double viscosity, double time_step);

struct FlowSettings {
  double viscosity = 1.0;  // kinematic, m^2/s
  double time_step = 1e-3;
  Vec3 body_force = Vec3::Zero();  // acceleration, e.g. a mean pressure gradient over rho
  // Beyond this Courant number (|u| dt / h) after a step the run stops as unstable: AB2 with
  // central differences is stable to about 0.5; a flow that exceeds 2 is blowing up.
  double courant_limit = 2.0;
  // The viscous term: Crank-Nicolson (three Krylov solves a step, no viscous limit), or explicit
  // by AB2 with the convective term (no solves; the construction refuses a time step whose
  // viscous number dt nu sum_d 1/h_d^2 exceeds AB2's 1/4, as CaNS does by default).
  enum class Viscous { crank_nicolson, explicit_ab2 } viscous = Viscous::crank_nicolson;
  // Constant mass flux (channels): > 0 holds the mean x velocity at this value, by a uniform
  // correction after each projection (x must be periodic); the mean pressure gradient that this
  // implies is driving_acceleration(). 0: the body force alone drives the flow.
  double bulk_velocity = 0;
  // Blend of the convection's face values towards upwind, in [0, 1] (flow/convection.hpp): 0 is
  // the energy-conserving central scheme; more adds numerical viscosity gamma |u| h / 2.
  double upwinding = 0;
  // The LES sub-grid model (flow/les/): "none" is DNS. Its stress is explicit, with convection.
  SubgridSettings subgrid = SubgridSettings{};
};

// Wall-clock seconds spent per stage, summed over the steps (MPI_Wtime on this rank).
struct StepTimings {
  double momentum = 0;  // the predictor's right-hand side and its three solves
  double forcing = 0;   // body forcing (ibm/)
  double poisson = 0;   // the pressure solve
  double other = 0;     // divergence, correction, outflow, stability check
  long poisson_iterations = 0;
  double total() const { return momentum + forcing + poisson + other; }
};

class NavierStokes {
 public:
  NavierStokes(const StaggeredGrid& grid, const FlowSettings& settings);
  virtual ~NavierStokes();
  NavierStokes(const NavierStokes&) = delete;
  NavierStokes& operator=(const NavierStokes&) = delete;

  // Each component evaluated at its own nodes; boundary faces keep their prescribed values.
  void set_velocity(const std::function<Vec3(const Vec3&)>& velocity);
  void set_pressure(const std::function<double(const Vec3&)>& pressure);
  // One time step: boundaries, predict, project. Solvers with body forces (ibm/) override it and
  // add their forcing between the predictor and the projection.
  virtual void step();

  Vec velocity(int c) const { return velocity_[c]; }
  Vec pressure_field() const { return pressure_; }
  const StaggeredGrid& grid() const { return grid_; }
  const FlowSettings& settings() const { return settings_; }
  double time() const { return time_; }
  long step_count() const { return steps_; }
  const SolveReport& poisson_report() const { return poisson_; }
  const std::array<SolveReport, 3>& velocity_reports() const { return velocity_reports_; }
  // Whether the pressure solve is on GMRES since CG broke down, in this run or the one it resumes.
  bool pressure_solve_on_gmres() const { return pressure_on_gmres_; }
  const StepTimings& timings() const { return timings_; }
  // The x acceleration that drives the flow: the body force, or at constant mass flux the mean
  // pressure gradient (over rho) that holds it, as estimated after the last step (in a channel of
  // half-height h, u_tau^2 / h).
  double driving_acceleration() const { return driving_; }
  // The LES model (nullptr in DNS) and the eddy viscosity of the last step's predictor.
  const SubgridModel* subgrid_model() const { return subgrid_.get(); }
  Vec eddy_viscosity() const { return eddy_viscosity_; }

  // The largest |div u| over the cells, and the kinetic energy 1/2 sum u^2 V (per unit density).
  double largest_divergence() const;
  // dt nu sum_d 1/h_d^2 at the smallest cells: at most 1/4 for the explicit viscous term.
  double viscous_number() const;
  // From this viscous number on the Crank-Nicolson velocity solves are direct where they can be
  // (-velocity_solver auto; docs/flow.md has the measurement that sets it).
  static constexpr double automatic_viscous_number = 0.5;
  // The largest |u_c| dt / h_c over the unknowns, and where it is.
  double courant_number(Vec3* where = nullptr) const;
  double kinetic_energy() const;
  // The volume average of each component over the domain (a bulk or superficial velocity).
  Vec3 mean_velocity() const;
  // A snapshot for ParaView: velocity (at the cell centres), pressure and vorticity in an HDF5
  // file, and an XDMF file of the same name beside it, with the case text as an attribute (for
  // plots). Collective (flow/field_output.cpp).
  void write_fields(const std::filesystem::path& h5_path, const std::string& case_text = "") const;
  // Checkpoints (flow/checkpoint.cpp): the state the next step reads, by global index, and which
  // systems' CG has broken down (their solvers stay GMRES in the resumed run too). Solvers with
  // state of their own (ibm/) add it. Both collective; read_state throws when the file's grid is
  // not this one.
  virtual void write_state(Hdf5Writer& h5) const;
  virtual void read_state(const std::filesystem::path& file);
  // A warm start: the velocity and pressure of another run's checkpoint, with the clock at zero so
  // that the first step starts the time scheme afresh (Euler, then AB2). On the same grid the
  // fields are read as they are; on another grid (the same periods) they are interpolated
  // (flow/interpolated_start.cpp). Only the flow's state: a solver's own (the IBM body's) starts
  // from this case.
  void start_from(const std::filesystem::path& file);
  // The ghosts of component c (or pressure) beyond non-periodic sides in a local copy of its
  // field: the boundary value of the tangential components, the face value of the normal one,
  // the inside value of the pressure (as the stencils here, and the coupling's interpolation, use).
  void fill_boundary_ghosts(int c, class LocalField& field) const;
  // The largest |u_c - exact_c| over the unknowns of all components (for tests).
  double largest_error(const std::function<Vec3(const Vec3&)>& exact) const;

  // Volume-averaged flow (issue 8; flow/voidage_projection.cpp): the fluid's volume fraction
  // eps per cell at the end of the coming step (coupling/void_fraction.hpp). From the first call
  // on, the projection makes the interstitial velocity satisfy the volume-averaged continuity
  //   (eps^(n+1) - eps^n) / dt + div(eps^(n+1) u^(n+1)) = 0,
  // by  div(eps grad phi) = (div(eps u*) + (eps^(n+1) - eps^n) / dt) / dt  (Krylov: the operator
  // changes with eps), eps on a face the mean of its two cells'. The first call takes
  // eps^n = eps^(n+1). Throws where eps leaves (0, 1]. Collective.
  void set_voidage(Vec voidage);
  // The momentum's form in volume-averaged flow (Zhou et al. 2010), per unit fluid mass:
  //   model A: Du/Dt = -grad p / rho + ... + g - F_A / (eps rho)  (the particles' share of the
  //            pressure stays in the fluid: -eps grad p; they feel -V_p grad p);
  //   model B: Du/Dt = -grad p / (eps rho) + ... + g - F_B / (eps rho)  (the particles carry it:
  //            F_B holds their drag over eps and Archimedes' upthrust -rho V_p g).
  // Model B's projection u = u* - dt grad(phi) / eps keeps the plain Laplacian in
  // div(eps u) = ..., so its pressure solve is the constant operator's (direct where it applies).
  // The body force stays per unit fluid mass (gravity) in both. Set before the first
  // set_voidage.
  enum class VolumeAveragedModel { a, b };
  void set_volume_averaged_model(VolumeAveragedModel model);
  VolumeAveragedModel volume_averaged_model() const { return model_; }
  bool volume_averaged() const { return volume_averaged_; }
  // The voidage of the last set_voidage (the current step's start after a step); nullptr before.
  Vec voidage() const { return volume_averaged_ ? Vec(voidage_) : nullptr; }
  // The largest |div(eps u) + (eps^(n+1) - eps^n) / dt| over the cells after a step, per cell
  // volume (the volume-averaged continuity's residual). Collective.
  double largest_continuity_residual() const;

 protected:
  // Between assembling the predictor and solving it: body forces (ibm/) read the explicit
  // predictor u~ = u^n + dt (the step's tendency with the viscous term at u^n), which they may
  // change as scratch, and add their forcing with add_forcing. The default adds nothing.
  virtual void add_body_forcing() {}
  // After the predictor's solve, before the projection: forcing that acts implicitly on u*
  // (the semi-implicit drag of dense suspensions, coupling/momentum_source.hpp) changes
  // velocity(c) in place. The default changes nothing.
  virtual void apply_implicit_forcing() {}
  Vec explicit_predictor(int c) const { return explicit_[c]; }
  // Adds to component c's predictor the forcing that changes the velocity by
  // `velocity_increment` over one step.
  void add_forcing(int c, Vec velocity_increment);
  // Adds to component c's predictor an acceleration (a force per unit mass of fluid).
  void add_acceleration(int c, Vec acceleration);
  void advance_outflow();
  void hold_mass_flux();
  void predict();
  void project();
  void check_stability() const;
  void finish_step() {
    time_ += settings_.time_step;
    ++steps_;
  }
  bool has_outflow() const { return has_outflow_; }

 private:
  void update_known_next_to(int d, int side);
  // Sets the normal velocity on side `side` of direction d to value(x) at each of its faces.
  void set_side_normal(int d, int side, const std::function<double(const Vec3&)>& value);
  bool checkpoint_on_this_grid(const std::filesystem::path& file) const;
  // The fields of a checkpoint on this grid, without the solvers' state (for a warm start too).
  void read_fields(const std::filesystem::path& file);
  // Puts the systems whose CG had broken down in the checkpointed run on GMRES again.
  void resume_fallbacks(const std::filesystem::path& file);
  void start_interpolated_from(const std::filesystem::path& file);
  void assemble_momentum_matrices();
  void assemble_poisson_matrix();
  void fill_poisson_matrix(const class LocalField* voidage);
  // div(eps u) V over a cell (eps = 1 without a voidage), u from the local copies.
  double volume_flux(const std::array<int, 3>& n, const class LocalField* const u[3],
                     const class LocalField* voidage) const;
  // Volume-averaged flow: div u of u^n at the cells around this rank's, and the volume-weighted
  // V u_c (div u)_face that turns the divergence form of the convection into u.grad u.
  void tabulate_divergence(const VelocityView& u);
  double non_conservative_correction(int c, const std::array<int, 3>& n,
                                     const VelocityView& u) const;
  // The factor of the pressure gradient on the c-face at n: 1, or 1 / eps on the face in model B.
  double pressure_gradient_factor(int c, const std::array<int, 3>& n,
                                  const class LocalField* voidage) const;
  // Model B's ghosted eps, which divides the pressure gradient; nullptr in model A and without one.
  std::unique_ptr<class LocalField> model_b_voidage() const;

  const StaggeredGrid& grid_;
  FlowSettings settings_;
  PetscDmHandle matrix_dm_;  // a star stencil of width 1 on the same layout, for the matrices
  std::array<PetscVecHandle, 3> velocity_, convection_old_, known_, volume_;
  std::array<PetscVecHandle, 3> rhs_, explicit_;
  PetscVecHandle pressure_, phi_, work_, poisson_rhs_;
  std::array<PetscMatHandle, 3> momentum_;
  PetscMatHandle poisson_matrix_;
  std::array<PetscKspHandle, 3> momentum_solver_;
  PetscKspHandle poisson_solver_;
  std::unique_ptr<class DirectSolver> direct_poisson_;                  // where it applies
  std::array<std::unique_ptr<class DirectSolver>, 3> direct_velocity_;  // where it pays
  std::unique_ptr<SubgridModel> subgrid_;                               // none in DNS
  PetscVecHandle eddy_viscosity_;  // nu_SGS at the cell centres (LES)
  SubgridStress subgrid_stress_;   // its stresses, tabulated each step
  // The normal velocity on each non-periodic side, over this rank's ghosted range across the
  // side: prescribed, or evolving by the convective outflow condition.
  struct SideValues {
    std::array<int, 2> begin{}, size{};
    std::vector<double> values;
    double& at(int a, int b) { return values[(a - begin[0]) * size[1] + (b - begin[1])]; }
    double at(int a, int b) const { return values[(a - begin[0]) * size[1] + (b - begin[1])]; }
  };
  std::array<std::array<SideValues, 2>, 3> side_normal_;
  bool has_outflow_ = false;
  SolveReport poisson_;
  std::array<SolveReport, 3> velocity_reports_;
  // Set once CG broke down in that system (krylov_solve.hpp left its solver on GMRES). A
  // checkpoint carries them, so that a resumed run solves as the run it continues did: without
  // them it would go back to CG until the next breakdown, and differ from then on.
  bool pressure_on_gmres_ = false;
  std::array<bool, 3> velocity_on_gmres_{};
  StepTimings timings_;
  double poisson_before_ = 0, momentum_before_ = 0, forcing_before_ = 0;
  double time_ = 0;
  long steps_ = 0;
  double driving_ = 0;
  bool volume_averaged_ = false;
  VolumeAveragedModel model_ = VolumeAveragedModel::a;
  PetscVecHandle voidage_, voidage_old_;  // eps^(n+1) and eps^n, cell centred
  std::vector<double> divergence_;        // div u^n over the owned cells and one layer around
};

}  // namespace shapeflow::flow
