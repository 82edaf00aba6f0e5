#include "flow/navier_stokes.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <utility>

#include "core/runtime/runtime.hpp"
#include "flow/les/subgrid_stress.hpp"

#include "flow/convection.hpp"
#include "flow/direct_solver.hpp"
#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"
#include "flow/krylov_solve.hpp"
#include "flow/laplacian.hpp"

namespace shapeflow::flow {

namespace {
void create_solver(MPI_Comm comm, Mat matrix, const char* prefix, KSPType type, PCType pc,
                   PetscKspHandle& ksp) {
  PETSC_CHECK(KSPCreate(comm, ksp.out()));
  PETSC_CHECK(KSPSetOperators(ksp, matrix, matrix));
  PETSC_CHECK(KSPSetOptionsPrefix(ksp, prefix));
  PETSC_CHECK(KSPSetType(ksp, type));
  PC preconditioner;
  PETSC_CHECK(KSPGetPC(ksp, &preconditioner));
  PETSC_CHECK(PCSetType(preconditioner, pc));
  PETSC_CHECK(KSPSetTolerances(ksp, 1e-8, 1e-50, PETSC_DEFAULT, 1000));
  PETSC_CHECK(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE));
  PETSC_CHECK(KSPSetFromOptions(ksp));
}

// -OPTION auto|direct|krylov (the Poisson's fft is direct's older name).
std::string solver_choice(const char* option) {
  char solver[32] = "auto";
  PETSC_CHECK(PetscOptionsGetString(nullptr, nullptr, option, solver, sizeof solver, nullptr));
  std::string choice = solver;
  if (choice == "fft") choice = "direct";
  if (choice != "auto" && choice != "direct" && choice != "krylov")
    throw Error(std::string(option) + " " + solver + ": expected auto, direct or krylov");
  return choice;
}

// A direct solve has no iterations; its residual is reported.
SolveReport direct_solve(DirectSolver& solver, Mat matrix, Vec rhs, Vec solution, Vec work) {
  solver.solve(rhs, solution);
  SolveReport report;
  PETSC_CHECK(MatMult(matrix, solution, work));
  PETSC_CHECK(VecAXPY(work, -1.0, rhs));
  PETSC_CHECK(VecNorm(work, NORM_2, &report.residual));
  return report;
}

// Every rank sees the collective breakdown; one line in the log is enough.
void warn_of_fallback(MPI_Comm comm, const SolveReport& report, const char* what, long step,
                      double time) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (report.cg_breakdown.empty() || rank != 0) return;
  spdlog::warn(
      "step {} (t = {:.6g} s): CG broke down in the {} solve ({}); GMRES redid it in {} "
      "iterations (residual {:.3e}) and solves this system from now on",
      step, time, what, report.cg_breakdown, report.iterations, report.residual);
}
}  // namespace

NavierStokes::NavierStokes(const StaggeredGrid& grid, const FlowSettings& settings)
    : grid_(grid), settings_(settings) {
  if (!(settings_.viscosity > 0)) throw Error("the viscosity must be positive");
  if (!(settings_.time_step > 0)) throw Error("the time step must be positive");
  if (!(settings_.upwinding >= 0 && settings_.upwinding <= 1))
    throw Error("the convection's upwinding must lie in [0, 1]");
  if (settings_.bulk_velocity > 0 && !grid_.periodic(0))
    throw Error("a constant mass flux (bulk_velocity) needs a periodic x direction");
  driving_ = settings_.body_force.x();
  // Matrices need only the 7-point star: a DM of that stencil on the same layout.
  const PetscInt *lx, *ly, *lz;
  PetscInt px, py, pz;
  PETSC_CHECK(DMDAGetOwnershipRanges(grid_.dm(), &lx, &ly, &lz));
  PETSC_CHECK(DMDAGetInfo(grid_.dm(), nullptr, nullptr, nullptr, nullptr, &px, &py, &pz, nullptr,
                          nullptr, nullptr, nullptr, nullptr, nullptr));
  DMBoundaryType type[3];
  for (int d = 0; d < 3; ++d)
    type[d] = grid_.periodic(d) ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_GHOSTED;
  PETSC_CHECK(DMDACreate3d(grid_.comm(), type[0], type[1], type[2], DMDA_STENCIL_STAR,
                           grid_.cells(0), grid_.cells(1), grid_.cells(2), px, py, pz, 1, 1, lx, ly,
                           lz, matrix_dm_.out()));
  PETSC_CHECK(DMSetUp(matrix_dm_));

  for (int c = 0; c < 3; ++c) {
    for (auto* v :
         {&velocity_[c], &convection_old_[c], &known_[c], &volume_[c], &rhs_[c], &explicit_[c]})
      PETSC_CHECK(DMCreateGlobalVector(grid_.dm(), v->out()));
    PETSC_CHECK(VecSet(velocity_[c], 0.0));
  }
  for (auto* v : {&pressure_, &phi_, &work_, &poisson_rhs_})
    PETSC_CHECK(DMCreateGlobalVector(grid_.dm(), v->out()));
  subgrid_ = make_subgrid_model(settings_.subgrid);
  if (subgrid_) {
    PETSC_CHECK(DMCreateGlobalVector(grid_.dm(), eddy_viscosity_.out()));
    PETSC_CHECK(VecSet(eddy_viscosity_, 0.0));
  }
  PETSC_CHECK(VecSet(pressure_, 0.0));
  PETSC_CHECK(VecSet(phi_, 0.0));
  const IndexRange& g = grid_.ghosted();
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic(d)) continue;
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      SideValues& v = side_normal_[d][side];
      v.begin = {g.begin[e1], g.begin[e2]};
      v.size = {g.size(e1), g.size(e2)};
      v.values.resize(std::size_t(v.size[0]) * v.size[1]);
      set_side_normal(
          d, side, [&](const Vec3& x) { return grid_.boundaries().normal_velocity(d, side, x); });
      has_outflow_ |= grid_.boundaries().side[d][side].kind == BoundaryKind::outflow;
    }
  }
  set_velocity([](const Vec3&) { return Vec3::Zero(); });
  assemble_poisson_matrix();
  if (settings_.viscous == FlowSettings::Viscous::explicit_ab2 && viscous_number() > 0.25)
    throw Error(fmt::format(
        "the time step {:.4g} is above the explicit viscous term's stability limit: its viscous "
        "number dt nu sum 1/h^2 is {:.3g}, AB2 allows 0.25; use a time step of at most {:.4g} or "
        "the Crank-Nicolson viscous term",
        settings_.time_step, viscous_number(), settings_.time_step * 0.25 / viscous_number()));
}

void NavierStokes::set_side_normal(int d, int side,
                                   const std::function<double(const Vec3&)>& value) {
  SideValues& v = side_normal_[d][side];
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  for (int a = v.begin[0]; a < v.begin[0] + v.size[0]; ++a)
    for (int b = v.begin[1]; b < v.begin[1] + v.size[1]; ++b) {
      std::array<int, 3> at{};
      at[d] = side == 0 ? 0 : grid_.cells(d);
      at[e1] = a;
      at[e2] = b;
      v.at(a, b) = value(grid_.position(d, at[0], at[1], at[2]));
    }
}

void NavierStokes::fill_boundary_ghosts(int c, LocalField& field) const {
  const IndexRange& o = grid_.owned();
  const IndexRange& g = grid_.ghosted();
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic(d)) continue;
    const int n = grid_.cells(d);
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    for (int s = 0; s < 2; ++s) {
      if ((s == 0 && o.begin[d] != 0) || (s == 1 && o.end[d] != n)) continue;
      const BoundaryCondition& bc = grid_.boundaries().side[d][s];
      const int first = s == 0 ? g.begin[d] : n, last = s == 0 ? 0 : g.end[d];
      for (int a = g.begin[e1]; a < g.end[e1]; ++a)
        for (int b = g.begin[e2]; b < g.end[e2]; ++b) {
          std::array<int, 3> at{};
          at[e1] = a;
          at[e2] = b;
          for (int x = first; x < last; ++x) {
            at[d] = x;
            double value;
            if (c == d) {
              value = side_normal_[d][s].at(a, b);
            } else if (c == pressure || !bc.tangential_dirichlet()) {
              std::array<int, 3> inside = at;
              inside[d] = s == 0 ? 0 : n - 1;
              value = field.at(inside);
            } else {
              value = bc.value_at(grid_.position(c, at[0], at[1], at[2]))(c);
            }
            field(at[0], at[1], at[2]) = value;
          }
          if (c == d && s == 0) {  // the owned lower boundary face
            at[d] = 0;
            field(at[0], at[1], at[2]) = side_normal_[d][s].at(a, b);
          }
        }
    }
  }
}

void NavierStokes::set_velocity(const std::function<Vec3(const Vec3&)>& velocity) {
  for (int c = 0; c < 3; ++c) {
    OwnedField u(grid_.dm(), velocity_[c]);
    for_owned(grid_, [&](const std::array<int, 3>& n) {
      const Vec3 at = grid_.position(c, n[0], n[1], n[2]);
      u(n[0], n[1], n[2]) = grid_.boundary_face(c, n[c])
                                ? grid_.boundaries().normal_velocity(c, n[c] == 0 ? 0 : 1, at)
                                : velocity(at)(c);
    });
  }
  assemble_momentum_matrices();
}

void NavierStokes::set_pressure(const std::function<double(const Vec3&)>& p) {
  OwnedField field(grid_.dm(), pressure_);
  for_owned(grid_, [&](const std::array<int, 3>& n) {
    field(n[0], n[1], n[2]) = p(grid_.position(pressure, n[0], n[1], n[2]));
  });
}

// (V/dt - nu/2 L) per component, with the prescribed values of the boundary faces and ghosts
// moved into known_ (nu times their weights), and the control volumes in volume_.
void NavierStokes::assemble_momentum_matrices() {
  const double dt = settings_.time_step, nu = settings_.viscosity;
  for (int c = 0; c < 3; ++c) {
    PETSC_CHECK(DMCreateMatrix(matrix_dm_, momentum_[c].out()));
    PETSC_CHECK(MatSetOption(momentum_[c], MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
    LocalField u(grid_.dm(), velocity_[c]);
    fill_boundary_ghosts(c, u);
    {
      OwnedField known(grid_.dm(), known_[c]);
      OwnedField volume(grid_.dm(), volume_[c]);
      for_owned(grid_, [&](const std::array<int, 3>& n) {
        MatStencil row{n[2], n[1], n[0], 0};
        const StencilRow r = laplacian_row(grid_, c, n);
        volume(n[0], n[1], n[2]) = r.volume;
        known(n[0], n[1], n[2]) = 0;
        if (grid_.boundary_face(c, n[c])) {
          const double diagonal = r.volume / dt;
          PETSC_CHECK(
              MatSetValuesStencil(momentum_[c], 1, &row, 1, &row, &diagonal, INSERT_VALUES));
          return;
        }
        MatStencil columns[10];
        double values[10];
        int count = 0;
        double b = 0;
        for (int e = 0; e < r.size; ++e) {
          const StencilEntry& entry = r.entries[e];
          const std::array<int, 3> at{n[0] + entry.offset[0], n[1] + entry.offset[1],
                                      n[2] + entry.offset[2]};
          if (entry.known) {
            b += entry.weight * u.at(at);
            continue;
          }
          columns[count] = MatStencil{at[2], at[1], at[0], 0};
          values[count] = -0.5 * nu * entry.weight;
          if (entry.offset == std::array<int, 3>{0, 0, 0}) values[count] += r.volume / dt;
          ++count;
        }
        known(n[0], n[1], n[2]) = nu * b;
        PETSC_CHECK(
            MatSetValuesStencil(momentum_[c], 1, &row, count, columns, values, INSERT_VALUES));
      });
    }
    PETSC_CHECK(MatAssemblyBegin(momentum_[c], MAT_FINAL_ASSEMBLY));
    PETSC_CHECK(MatAssemblyEnd(momentum_[c], MAT_FINAL_ASSEMBLY));
    create_solver(grid_.comm(), momentum_[c], "velocity_", KSPGMRES, PCJACOBI, momentum_solver_[c]);
  }
  // Where the viscous number is large the Jacobi-preconditioned iterations grow with it (200 and
  // more at Re 0.1 in the DNS box) while a direct solve costs the same at any viscous number:
  // -velocity_solver auto takes it from automatic_viscous_number on (docs/flow.md), direct
  // wherever it applies, krylov never.
  const std::string choice = solver_choice("-velocity_solver");
  const bool implicit = settings_.viscous != FlowSettings::Viscous::explicit_ab2;
  const int limit = choice == "direct" ? -1 : DirectSolver::automatic_dense_limit;
  bool applies = implicit;
  for (int c = 0; c < 3; ++c) applies &= DirectSolver::line_direction(grid_, c, limit) >= 0;
  if (choice == "direct" && !applies)
    throw Error(
        "-velocity_solver direct: the grid needs a direction that is not periodic, and the "
        "viscous term implicit");
  const bool direct =
      applies &&
      (choice == "direct" || (choice == "auto" && viscous_number() >= automatic_viscous_number));
  for (int c = 0; c < 3; ++c)
    direct_velocity_[c] =
        direct ? std::make_unique<DirectSolver>(grid_, c, 1 / dt, 0.5 * nu) : nullptr;
}

// -L for the pressure correction (symmetric positive semi-definite; the constants are its null
// space, as no side fixes the pressure).
void NavierStokes::assemble_poisson_matrix() {
  // The solver per case: on a uniform grid hypre's structured multigrid PFMG (the matrix in
  // hypre's struct format; 4 times faster than BoomerAMG on the periodic channel of the
  // benchmark), on a stretched one BoomerAMG on PETSc's AIJ (PFMG then needs ten times the
  // iterations). -poisson_mat_type and -poisson_pc_type choose otherwise.
  bool uniform = true;
  for (int d = 0; d < 3; ++d) uniform &= grid_.axis(d).largest_growth() < 1 + 1e-9;
  char mat_type[64] = "";
  PetscBool set = PETSC_FALSE;
  PETSC_CHECK(
      PetscOptionsGetString(nullptr, "poisson_", "-mat_type", mat_type, sizeof mat_type, &set));
  // A volume-averaged flow refills the operator every step: AIJ, which takes new values.
  const bool structured =
      !volume_averaged_ && (set ? std::string(mat_type) == MATHYPRESTRUCT : uniform);
  PETSC_CHECK(DMSetMatType(matrix_dm_, structured ? MATHYPRESTRUCT : MATAIJ));
  PETSC_CHECK(DMCreateMatrix(matrix_dm_, poisson_matrix_.out()));
  PETSC_CHECK(DMSetMatType(matrix_dm_, MATAIJ));
  fill_poisson_matrix(nullptr);
  MatNullSpace constants;
  PETSC_CHECK(MatNullSpaceCreate(grid_.comm(), PETSC_TRUE, 0, nullptr, &constants));
  PETSC_CHECK(MatSetNullSpace(poisson_matrix_, constants));
  PETSC_CHECK(MatNullSpaceDestroy(&constants));
  // BoomerAMG for the 7-point Laplacian of a stretched 3D grid, hypre's advice for 3D problems:
  // HMIS coarsening with extended+i interpolation truncated to 4 entries per row keeps the coarse
  // operators sparse (PETSc's defaults, Falgout coarsening and classical interpolation, make them
  // dense); aggressive coarsening on the first level and Chebyshev smoothing make each cycle
  // cheaper than the extra iterations cost. On the sphere benchmark (390k cells, 2 ranks) the
  // solve takes 1.19e-6 s per cell-step with these (14.7 iterations), 1.52e-6 without the last
  // two (8.4), 3.0e-6 with PETSc's defaults and strength 0.5 (8.9). Options given on the command
  // line or in PETSC_OPTIONS take over.
  const std::pair<const char*, const char*> amg_defaults[] = {
      {"-poisson_pc_hypre_boomeramg_coarsen_type", "HMIS"},
      {"-poisson_pc_hypre_boomeramg_interp_type", "ext+i"},
      {"-poisson_pc_hypre_boomeramg_P_max", "4"},
      {"-poisson_pc_hypre_boomeramg_strong_threshold", "0.25"},
      {"-poisson_pc_hypre_boomeramg_agg_nl", "1"},
      {"-poisson_pc_hypre_boomeramg_relax_type_all", "Chebyshev"},
  };
  for (const auto& [name, value] : amg_defaults) {
    PetscBool given = PETSC_FALSE;
    PETSC_CHECK(PetscOptionsHasName(nullptr, nullptr, name, &given));
    if (!given) PETSC_CHECK(PetscOptionsSetValue(nullptr, name, value));
  }
  create_solver(grid_.comm(), poisson_matrix_, "poisson_", KSPCG, structured ? PCPFMG : PCHYPRE,
                poisson_solver_);
  // A direction that is not periodic, and dense transforms of modest size along the others:
  // the direct solver (FFTs along periodic, uniform directions, eigenvectors along the others;
  // -poisson_solver krylov keeps CG, -poisson_solver direct takes it whatever the transforms'
  // size; fft is direct's older name).
  const std::string choice = solver_choice("-poisson_solver");
  const int limit = choice == "direct" ? -1 : DirectSolver::automatic_dense_limit;
  const bool direct_applies = DirectSolver::line_direction(grid_, pressure, limit) >= 0;
  if (choice == "direct" && (!direct_applies || volume_averaged_))
    throw Error(
        "-poisson_solver direct: the grid needs a direction that is not periodic, and a flow "
        "that is not volume-averaged");
  direct_poisson_.reset();
  if (choice != "krylov" && direct_applies && !volume_averaged_)
    direct_poisson_ = std::make_unique<DirectSolver>(grid_, pressure, 0.0, 1.0);
}

NavierStokes::~NavierStokes() = default;

// The mean pressure gradient drives the predictor with its last estimate; a uniform shift of u
// along the periodic x (divergence free) then puts the mean back at the bulk velocity, and the
// shift over the step corrects the estimate. In a steady flow the shift vanishes and the driving
// is the flow's own pressure gradient (not a splitting of it between the viscous step and the
// shift, which would leave an O(dt) error at the walls).
void NavierStokes::hold_mass_flux() {
  const double shift = settings_.bulk_velocity - mean_velocity().x();
  PETSC_CHECK(VecShift(velocity_[0], shift));
  driving_ += shift / settings_.time_step;
}

void NavierStokes::step() {
  const double start = MPI_Wtime();
  if (has_outflow_) advance_outflow();
  predict();
  project();
  if (settings_.bulk_velocity > 0) hold_mass_flux();
  finish_step();
  check_stability();
  const double poisson = timings_.poisson, momentum = timings_.momentum, forcing = timings_.forcing;
  timings_.other += MPI_Wtime() - start - (poisson - poisson_before_) -
                    (momentum - momentum_before_) - (forcing - forcing_before_);
  poisson_before_ = poisson;
  momentum_before_ = momentum;
  forcing_before_ = forcing;
}

std::unique_ptr<LocalField> NavierStokes::model_b_voidage() const {
  if (!volume_averaged_ || model_ != VolumeAveragedModel::b) return nullptr;
  return std::make_unique<LocalField>(grid_.dm(), voidage_);
}

// rhs = (V/dt) u^n - (3/2 N^n - 1/2 N^(n-1)) + nu/2 (L u^n + b) + nu/2 b - V grad p^n + V f,
// with (nu/2) L u^n = (V/dt) u^n - M u^n from the assembled matrix M = V/dt - nu/2 L.
void NavierStokes::predict() {
  const double started = MPI_Wtime();
  const double dt = settings_.time_step;
  LocalField u0(grid_.dm(), velocity_[0]), u1(grid_.dm(), velocity_[1]),
      u2(grid_.dm(), velocity_[2]);
  LocalField* u[3] = {&u0, &u1, &u2};
  for (int c = 0; c < 3; ++c) fill_boundary_ghosts(c, *u[c]);
  const VelocityView view{&u0, &u1, &u2};
  LocalField p(grid_.dm(), pressure_);
  const std::unique_ptr<LocalField> eps = model_b_voidage();
  const bool explicit_viscous = settings_.viscous == FlowSettings::Viscous::explicit_ab2;
  // LES: the eddy viscosity of u^n, with zero beyond the non-periodic sides (the walls').
  std::unique_ptr<LocalField> nu_t;
  if (subgrid_) {
    subgrid_->eddy_viscosity(grid_, view, settings_.viscosity, eddy_viscosity_);
    nu_t = std::make_unique<LocalField>(grid_.dm(), eddy_viscosity_);
    const IndexRange& g = grid_.ghosted();
    for (int k = g.begin[2]; k < g.end[2]; ++k)
      for (int j = g.begin[1]; j < g.end[1]; ++j)
        for (int i = g.begin[0]; i < g.end[0]; ++i) {
          const int at[3] = {i, j, k};
          for (int d = 0; d < 3; ++d)
            if (!grid_.periodic(d) && (at[d] < 0 || at[d] >= grid_.cells(d))) (*nu_t)(i, j, k) = 0;
        }
    subgrid_stress_.tabulate(grid_, view, *nu_t);
  }
  // Volume-averaged flow: u.grad u = div(u u) - u div u, div u no longer zero.
  if (volume_averaged_) tabulate_divergence(view);
  // The explicit terms: convection less the sub-grid stress's divergence.
  auto explicit_terms = [&](int c, const std::array<int, 3>& n) {
    double convection = convection_at(grid_, c, n, view, settings_.upwinding);
    if (volume_averaged_) convection -= non_conservative_correction(c, n, view);
    return nu_t ? convection - subgrid_stress_.divergence_at(grid_, c, n) : convection;
  };
  for (int c = 0; c < 3; ++c) {
    PETSC_CHECK(MatMult(momentum_[c], velocity_[c], work_));
    OwnedField rhs(grid_.dm(), rhs_[c]), mu(grid_.dm(), work_), known(grid_.dm(), known_[c]),
        volume(grid_.dm(), volume_[c]), old(grid_.dm(), convection_old_[c]),
        tilde(grid_.dm(), explicit_[c]);
    for_owned(grid_, [&](const std::array<int, 3>& n) {
      const double V = volume(n[0], n[1], n[2]);
      const double un = u[c]->at(n);
      if (grid_.boundary_face(c, n[c])) {
        rhs(n[0], n[1], n[2]) = V / dt * un;
        tilde(n[0], n[1], n[2]) = un;
        return;
      }
      const double grad_p = pressure_gradient_factor(c, n, eps.get()) *
                            (p.at(n) - p.at(shifted(n, c, -1))) / grid_.control_width(c, c, n[c]);
      const double source = -V * grad_p + V * (c == 0 ? driving_ : settings_.body_force(c));
      if (explicit_viscous) {
        // V/dt (u* - u^n) = -(3/2 E^n - 1/2 E^(n-1)) + sources, E = N - nu (L u^n + b), with
        // nu (L u^n + b) = 2 (V/dt u^n - M u^n) + nu b from the assembled M = V/dt - nu/2 L.
        const double E = explicit_terms(c, n) -
                         (2 * (V / dt * un - mu(n[0], n[1], n[2])) + known(n[0], n[1], n[2]));
        const double previous = steps_ == 0 ? E : old(n[0], n[1], n[2]);
        old(n[0], n[1], n[2]) = E;
        const double r = V / dt * un - (1.5 * E - 0.5 * previous) + source;
        rhs(n[0], n[1], n[2]) = r;
        tilde(n[0], n[1], n[2]) = dt / V * r;
        return;
      }
      const double N = explicit_terms(c, n);
      const double previous = steps_ == 0 ? N : old(n[0], n[1], n[2]);
      old(n[0], n[1], n[2]) = N;
      const double r = 2 * V / dt * un - mu(n[0], n[1], n[2]) + known(n[0], n[1], n[2]) -
                       (1.5 * N - 0.5 * previous) + source;
      rhs(n[0], n[1], n[2]) = r;
      // The explicit predictor u~ = u^n + dt/V (the whole right-hand side with the viscous term
      // at u^n) = u^n + dt/V (rhs - M u^n), for forcing that must see this step's tendency.
      tilde(n[0], n[1], n[2]) = un + dt / V * (r - mu(n[0], n[1], n[2]));
    });
  }
  const double forcing_started = MPI_Wtime();
  add_body_forcing();
  const double forcing_ended = MPI_Wtime();
  timings_.forcing += forcing_ended - forcing_started;
  for (int c = 0; c < 3; ++c) {
    if (explicit_viscous) {  // u* = dt/V rhs: no solve
      PETSC_CHECK(VecPointwiseDivide(velocity_[c], rhs_[c], volume_[c]));
      PETSC_CHECK(VecScale(velocity_[c], dt));
      velocity_reports_[c] = SolveReport{};
      continue;
    }
    velocity_reports_[c] =
        direct_velocity_[c]
            ? direct_solve(*direct_velocity_[c], momentum_[c], rhs_[c], velocity_[c], work_)
            : checked_solve(momentum_solver_[c], rhs_[c], velocity_[c], "velocity", steps_);
    velocity_on_gmres_[c] |= !velocity_reports_[c].cg_breakdown.empty();
    warn_of_fallback(grid_.comm(), velocity_reports_[c], "velocity", steps_, time_);
  }
  const double implicit_started = MPI_Wtime();
  apply_implicit_forcing();
  const double implicit_seconds = MPI_Wtime() - implicit_started;
  timings_.forcing += implicit_seconds;
  timings_.momentum += MPI_Wtime() - started - (forcing_ended - forcing_started) - implicit_seconds;
}

void NavierStokes::add_forcing(int c, Vec velocity_increment) {
  // rhs += V / dt * (the velocity the forcing adds over one step).
  PETSC_CHECK(VecPointwiseMult(work_, velocity_increment, volume_[c]));
  PETSC_CHECK(VecAXPY(rhs_[c], 1.0 / settings_.time_step, work_));
}

void NavierStokes::add_acceleration(int c, Vec acceleration) {
  PETSC_CHECK(VecPointwiseMult(work_, acceleration, volume_[c]));
  PETSC_CHECK(VecAXPY(rhs_[c], 1.0, work_));
}

// -L phi = -V div(u*) / dt; then u = u* - dt grad(phi) on the faces that are not prescribed
// (volume-averaged model B: u = u* - dt grad(phi) / eps, with the same -L).
void NavierStokes::project() {
  const double dt = settings_.time_step;
  {
    LocalField u0(grid_.dm(), velocity_[0]), u1(grid_.dm(), velocity_[1]),
        u2(grid_.dm(), velocity_[2]);
    LocalField* u[3] = {&u0, &u1, &u2};
    for (int c = 0; c < 3; ++c) fill_boundary_ghosts(c, *u[c]);
    OwnedField rhs(grid_.dm(), poisson_rhs_);
    if (!volume_averaged_) {
      for_owned(grid_, [&](const std::array<int, 3>& n) {
        rhs(n[0], n[1], n[2]) = -volume_flux(n, u, nullptr) / dt;
      });
    } else {
      // The fluid volume a cell gains over the step enters as a source of flux.
      const LocalField eps(grid_.dm(), voidage_);
      const OwnedField before(grid_.dm(), voidage_old_);
      for_owned(grid_, [&](const std::array<int, 3>& n) {
        double volume = 1;
        for (int d = 0; d < 3; ++d) volume *= grid_.axis(d).width(n[d]);
        const double gained = volume * (eps.at(n) - before(n[0], n[1], n[2])) / dt;
        rhs(n[0], n[1], n[2]) = -(volume_flux(n, u, &eps) + gained) / dt;
      });
    }
  }
  MatNullSpace constants;
  PETSC_CHECK(MatGetNullSpace(poisson_matrix_, &constants));
  PETSC_CHECK(MatNullSpaceRemove(constants, poisson_rhs_));
  const double poisson_started = MPI_Wtime();
  poisson_ = direct_poisson_
                 ? direct_solve(*direct_poisson_, poisson_matrix_, poisson_rhs_, phi_, work_)
                 : checked_solve(poisson_solver_, poisson_rhs_, phi_, "pressure", steps_);
  pressure_on_gmres_ |= !poisson_.cg_breakdown.empty();
  warn_of_fallback(grid_.comm(), poisson_, "pressure", steps_, time_);
  timings_.poisson += MPI_Wtime() - poisson_started;
  timings_.poisson_iterations += poisson_.iterations;
  {
    LocalField phi(grid_.dm(), phi_);
    const std::unique_ptr<LocalField> eps = model_b_voidage();
    for (int c = 0; c < 3; ++c) {
      OwnedField u(grid_.dm(), velocity_[c]);
      for_owned(grid_, [&](const std::array<int, 3>& n) {
        if (grid_.boundary_face(c, n[c])) return;
        u(n[0], n[1], n[2]) -= dt * pressure_gradient_factor(c, n, eps.get()) *
                               (phi.at(n) - phi.at(shifted(n, c, -1))) /
                               grid_.control_width(c, c, n[c]);
      });
    }
  }
  PETSC_CHECK(VecAXPY(pressure_, 1.0, phi_));
}

}  // namespace shapeflow::flow
