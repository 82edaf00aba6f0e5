// The projection scheme against exact solutions: Taylor-Green vortex decay (second order in space
// and in time), Poiseuille and Couette flow (exact on the grid to the solver tolerance), and a
// discretely divergence-free field after every step.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/error.hpp"
#include "core/io/hdf5_file.hpp"
#include "flow/field_access.hpp"
#include "flow_fixtures.hpp"

namespace shapeflow::flow {
namespace {

// Largest velocity error at t_end of the Taylor-Green vortex on n x n cells with time step dt.
double taylor_green_error(int n, double dt, double t_end, double* divergence = nullptr) {
  const test::TaylorGreen tg{0.1};
  const StaggeredGrid grid = test::periodic_box(PETSC_COMM_SELF, n);
  NavierStokes flow(grid, {.viscosity = tg.nu, .time_step = dt});
  flow.set_velocity([&](const Vec3& x) { return tg.velocity(x, 0); });
  flow.set_pressure([&](const Vec3& x) { return tg.pressure(x, 0); });
  const long steps = std::lround(t_end / dt);
  for (long s = 0; s < steps; ++s) flow.step();
  if (divergence) *divergence = flow.largest_divergence();
  return flow.largest_error([&](const Vec3& x) { return tg.velocity(x, flow.time()); });
}

class FlowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    PetscOptionsSetValue(nullptr, "-poisson_ksp_rtol", "1e-12");
    PetscOptionsSetValue(nullptr, "-velocity_ksp_rtol", "1e-12");
  }
};

// Space: at a fixed Courant number the error falls as h^2 (the time error, O(dt^2), falls with it).
TEST_F(FlowTest, TaylorGreenConvergesAtSecondOrderInSpace) {
  double previous = 0, divergence = 0;
  for (int n : {16, 32, 64}) {
    const double h = 2 * pi / n;
    const double e = taylor_green_error(n, 0.5 * h, 1.0, &divergence);
    if (previous > 0) {
      const double order = std::log2(previous / e);
      std::printf("Taylor-Green n = %d: error %.3e, order %.2f, |div u| %.1e\n", n, e, order,
                  divergence);
      EXPECT_NEAR(order, 2.0, 0.15) << "n = " << n;
    } else {
      std::printf("Taylor-Green n = %d: error %.3e\n", n, e);
    }
    EXPECT_LT(divergence, 1e-9);
    previous = e;
  }
}

// Time: on one grid, the kinetic energy at t = 1 for dt = 1/10, 1/20, 1/40, 1/80; the differences
// of successive runs fall by 2^p for a scheme of order p (Richardson), whatever the spatial
// error, which is the same in every run.
// Both viscous schemes: Crank-Nicolson from dt = 1/10, and the explicit AB2 term from dt = 1/40
// (viscous number 0.19 there, below AB2's 1/4).
class TaylorGreenInTime : public FlowTest,
                          public ::testing::WithParamInterface<FlowSettings::Viscous> {};

TEST_P(TaylorGreenInTime, ConvergesAtSecondOrderInTime) {
  const int n = 32;
  const test::TaylorGreen tg{0.1};
  auto run = [&](double dt) {
    const StaggeredGrid grid = test::periodic_box(PETSC_COMM_SELF, n);
    NavierStokes flow(grid, {.viscosity = tg.nu, .time_step = dt, .viscous = GetParam()});
    flow.set_velocity([&](const Vec3& x) { return tg.velocity(x, 0); });
    flow.set_pressure([&](const Vec3& x) { return tg.pressure(x, 0); });
    for (long s = 0; s < std::lround(1.0 / dt); ++s) flow.step();
    return flow.kinetic_energy();
  };
  const double first = GetParam() == FlowSettings::Viscous::crank_nicolson ? 10 : 40;
  const double k1 = run(1 / first), k2 = run(1 / (2 * first)), k3 = run(1 / (4 * first)),
               k4 = run(1 / (8 * first));
  const double o1 = std::log2(std::abs(k1 - k2) / std::abs(k2 - k3));
  const double o2 = std::log2(std::abs(k2 - k3) / std::abs(k3 - k4));
  std::printf(
      "kinetic energy differences at dt = 1/%.0f to 1/%.0f: %.3e %.3e %.3e, orders %.2f %.2f\n",
      first, 8 * first, std::abs(k1 - k2), std::abs(k2 - k3), std::abs(k3 - k4), o1, o2);
  EXPECT_NEAR(o2, 2.0, 0.2);
}

INSTANTIATE_TEST_SUITE_P(FlowTest, TaylorGreenInTime,
                         ::testing::Values(FlowSettings::Viscous::crank_nicolson,
                                           FlowSettings::Viscous::explicit_ab2),
                         [](const auto& info) {
                           return info.param == FlowSettings::Viscous::crank_nicolson
                                      ? "CrankNicolson"
                                      : "ExplicitAB2";
                         });

// The explicit viscous term reaches the same exact Poiseuille profile (its steady state solves
// the same discrete equations), and a step above its stability limit is refused with the limit.
TEST_F(FlowTest, ExplicitViscousPoiseuilleIsExactAndItsLimitIsEnforced) {
  const double nu = 0.01, G = 1e-3, H = 1.0;
  auto exact = [&](const Vec3& x) { return Vec3(G / (2 * nu) * x.y() * (H - x.y()), 0, 0); };
  const StaggeredGrid grid = test::channel(PETSC_COMM_SELF, 8, H);
  const double h = H / 8;  // the periodic directions have 4 cells of 1/4
  const double limit = 0.25 / (nu * (1 / (h * h) + 2 / (0.25 * 0.25)));
  NavierStokes flow(grid, {.viscosity = nu,
                           .time_step = 0.9 * limit,
                           .body_force = Vec3(G, 0, 0),
                           .viscous = FlowSettings::Viscous::explicit_ab2});
  EXPECT_NEAR(flow.viscous_number(), 0.9 * 0.25, 1e-12);
  // From rest the slowest mode decays as exp(-nu pi^2 t / H^2): 2e-11 of it is left at t = 250.
  const long steps = std::lround(250 / (0.9 * limit));
  for (long s = 0; s < steps; ++s) flow.step();
  const double error = flow.largest_error(exact) / (G / (8 * nu) * H * H);
  std::printf("explicit viscous Poiseuille after %ld steps: largest error / peak %.2e\n", steps,
              error);
  EXPECT_LT(error, 1e-9);
  try {
    NavierStokes too_large(grid, {.viscosity = nu,
                                  .time_step = 1.1 * limit,
                                  .viscous = FlowSettings::Viscous::explicit_ab2});
    FAIL() << "a step above the explicit viscous limit was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos) << e.what();
  }
}

// At constant mass flux a plug flow U_b develops into Poiseuille's profile G / (2 nu) y (H - y),
// and the driving the solver finds is its pressure gradient G. The solver's bulk velocity is the
// volume sum over the cells (the midpoint rule), whose mean of y (H - y) is H^2/6 + h^2/12, so
// G = 2 nu U_b / (H^2/6 + h^2/12): 0.8% below the continuous 12 nu U_b / H^2 at h = H/8.
TEST_F(FlowTest, ConstantMassFluxReachesPoiseuilleAndItsPressureGradient) {
  const double nu = 0.05, bulk = 0.3, H = 1.0;
  const StaggeredGrid grid = test::channel(PETSC_COMM_SELF, 8, H);
  NavierStokes flow(grid, {.viscosity = nu, .time_step = 0.05, .bulk_velocity = bulk});
  flow.set_velocity([&](const Vec3&) { return Vec3(bulk, 0, 0); });
  // The slowest mode decays as exp(-4 pi^2 nu t / H^2) (the plug's deviation is symmetric): 1e-12
  // of it is left at t = 15.
  for (int s = 0; s < 300; ++s) {
    flow.step();
    EXPECT_NEAR(flow.mean_velocity().x(), bulk, 1e-13);
  }
  const double h = H / 8, gradient = 2 * nu * bulk / (H * H / 6 + h * h / 12);
  const double error = flow.largest_error(
      [&](const Vec3& x) { return Vec3(gradient / (2 * nu) * x.y() * (H - x.y()), 0, 0); });
  std::printf("constant mass flux: largest error / peak %.2e, driving %.8e (expected %.8e)\n",
              error / (1.5 * bulk), flow.driving_acceleration(), gradient);
  EXPECT_LT(error / (1.5 * bulk), 1e-9);
  EXPECT_NEAR(flow.driving_acceleration(), gradient, 1e-9 * gradient);
  Boundaries closed = Boundaries::all_periodic();  // walls across x: no mass flux to hold
  closed.side[0][0] = closed.side[0][1] = BoundaryCondition::wall();
  closed.side[1][0] = closed.side[1][1] = BoundaryCondition::wall();
  const StaggeredGrid box(
      PETSC_COMM_SELF,
      {Axis::uniform(0, 1, 4), Axis::uniform(0, H, 8), Axis::uniform(0, 1, 4, true)}, closed);
  EXPECT_THROW(NavierStokes(box, {.viscosity = nu, .time_step = 0.05, .bulk_velocity = bulk}),
               Error);
}

// Plane Poiseuille flow driven by a body force G: u = G / (2 nu) y (H - y). The quadratic wall
// closure and the central interior stencil are exact for it, so the grid solution equals the
// exact profile to the solver tolerance whatever the resolution; from rest it is reached too.
TEST_F(FlowTest, PoiseuilleIsExactOnTheGrid) {
  const double nu = 0.01, G = 1e-3, H = 1.0;
  auto exact = [&](const Vec3& x) { return Vec3(G / (2 * nu) * x.y() * (H - x.y()), 0, 0); };
  const StaggeredGrid grid = test::channel(PETSC_COMM_SELF, 12, H);
  const double h = H / 12;
  NavierStokes flow(grid,
                    {.viscosity = nu, .time_step = 10 * h * h / nu, .body_force = Vec3(G, 0, 0)});
  for (int s = 0; s < 400; ++s) flow.step();
  const double peak = G / (8 * nu) * H * H;
  const double error = flow.largest_error(exact) / peak;
  std::printf("Poiseuille from rest after 400 steps: largest error / peak velocity %.2e\n", error);
  EXPECT_LT(error, 1e-9);
  EXPECT_LT(flow.largest_divergence(), 1e-12);
}

// Couette flow between a wall at rest and one moving at U: u = U y / H, exact on the grid. The
// step keeps the Courant number at 0.5 (explicit convection).
TEST_F(FlowTest, CouetteIsExactOnTheGrid) {
  const double nu = 0.1, U = 0.2, H = 1.0;
  const StaggeredGrid grid = test::channel(PETSC_COMM_SELF, 10, H, U);
  const double h = H / 10;
  NavierStokes flow(grid, {.viscosity = nu, .time_step = 0.5 * h / U});
  for (int s = 0; s < 400; ++s) flow.step();
  const double error =
      flow.largest_error([&](const Vec3& x) { return Vec3(U * x.y() / H, 0, 0); }) / U;
  std::printf("Couette from rest after 400 steps: largest error / wall speed %.2e\n", error);
  EXPECT_LT(error, 1e-9);
}

// A developed Poiseuille profile let in at x = 0 and out through a convective outflow at x = L,
// from a fluid at rest: the channel fills with the same profile and a uniform pressure gradient
// -12 nu U_mean / H^2, exact on the grid (the profile is quadratic, the outflow has nothing to
// convect). The outflow correction keeps the mass balance to rounding.
TEST_F(FlowTest, InflowAndOutflowCarryPoiseuilleThrough) {
  const double nu = 0.05, H = 1.0, U = 0.3;  // U: the mean velocity
  auto profile = [&](const Vec3& x) { return Vec3(6 * U * x.y() * (H - x.y()) / (H * H), 0, 0); };
  Boundaries b = Boundaries::all_periodic();
  b.side[0][0] = BoundaryCondition::inflow(profile);
  b.side[0][1] = BoundaryCondition::outflow(Vec3(U, 0, 0));
  b.side[1][0] = BoundaryCondition::wall();
  b.side[1][1] = BoundaryCondition::wall();
  const StaggeredGrid grid(
      PETSC_COMM_SELF,
      {Axis::uniform(0, 3, 24), Axis::uniform(0, H, 10), Axis::uniform(0, 0.5, 4, true)}, b);
  NavierStokes flow(grid, {.viscosity = nu, .time_step = 0.4 * 0.125 / (1.5 * U)});
  for (int s = 0; s < 700; ++s) flow.step();
  const double error = flow.largest_error(profile) / (1.5 * U);
  std::printf("Poiseuille through inflow and outflow: largest error / peak %.2e, |div u| %.1e\n",
              error, flow.largest_divergence());
  EXPECT_LT(error, 1e-8);
  EXPECT_LT(flow.largest_divergence(), 1e-10);
  OwnedField p(grid.dm(), flow.pressure_field());
  const double gradient =
      (p(20, 5, 2) - p(4, 5, 2)) / (grid.axis(0).centre(20) - grid.axis(0).centre(4));
  const double expected = -12 * nu * U / (H * H);
  std::printf("pressure gradient %.6e, expected %.6e\n", gradient, expected);
  EXPECT_NEAR(gradient / expected, 1.0, 1e-8);
}

// Convection far beyond its stability limit (Courant number 20) grows rounding errors until the
// run stops, naming the step, the place and the cause, before any NaN reaches a solver.
TEST_F(FlowTest, UnstableRunStopsWithStepPlaceAndCause) {
  const StaggeredGrid grid = test::channel(PETSC_COMM_SELF, 10, 1.0, 0.2);
  NavierStokes flow(grid, {.viscosity = 0.01, .time_step = 10});
  try {
    for (int s = 0; s < 400; ++s) flow.step();
    FAIL() << "the unstable run did not stop";
  } catch (const Error& e) {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("step "), std::string::npos);
    EXPECT_NE(what.find(" at ("), std::string::npos);
    EXPECT_NE(what.find("unstable"), std::string::npos);
  }
}

// Steps of a flow through a duct stretched towards its walls (BoomerAMG, not PFMG, on CG); with
// `indefinite`, BoomerAMG's smoother is symmetric SOR/Jacobi at an outer weight of 2.2, beyond
// the 2 up to which SSOR is positive definite (Saad 2003, section 4.1), so that CG breaks down.
// The gathered velocity, how many of the steps CG broke down in, and whether the pressure solve
// ended on GMRES.
struct DuctRun {
  std::array<std::vector<double>, 3> velocity;
  int breakdowns = 0;
  double largest_divergence = 0;
  bool on_gmres = false;
};

// The duct's steps from `first` to `last`: from its initial field, or with `resume` from a
// checkpoint (read_state) or a warm start (start_from) of that file; with `checkpoint`, the
// state at `last` is written there.
struct DuctSteps {
  bool indefinite = false;
  int first = 0, last = 5;
  enum class From { initial_field, checkpoint, warm_start } from = From::initial_field;
  std::filesystem::path resume{}, checkpoint{};
};

DuctRun duct_steps(const DuctSteps& how) {
  Boundaries b = Boundaries::all_periodic();
  for (int d : {1, 2})
    for (int side : {0, 1}) b.side[d][side] = BoundaryCondition::wall();
  const StaggeredGrid grid(
      PETSC_COMM_SELF,
      {Axis::uniform(0, 2 * pi, 12, true), Axis::stretched(0, 2, 0.6, 1.4, 0.1, 1.2),
       Axis::stretched(0, 2, 0.6, 1.4, 0.1, 1.2)},
      b);
  PetscOptionsSetValue(nullptr, "-poisson_solver", "krylov");
  // CG with the default Chebyshev smoother can itself turn indefinite near 1e-11 on stretched
  // grids (tests/flow/test_direct_solver.cpp): 1e-10 keeps the reference run on CG.
  PetscOptionsSetValue(nullptr, "-poisson_ksp_rtol", "1e-10");
  if (how.indefinite) {
    PetscOptionsSetValue(nullptr, "-poisson_pc_hypre_boomeramg_relax_type_all",
                         "symmetric-SOR/Jacobi");
    PetscOptionsSetValue(nullptr, "-poisson_pc_hypre_boomeramg_outer_relax_weight_all", "2.2");
  }
  DuctRun r;
  {
    NavierStokes flow(grid, {.viscosity = 0.5, .time_step = 0.02, .body_force = Vec3(1, 0, 0)});
    if (how.from == DuctSteps::From::checkpoint) flow.read_state(how.resume);
    if (how.from == DuctSteps::From::warm_start) flow.start_from(how.resume);
    if (how.from == DuctSteps::From::initial_field)
      flow.set_velocity([](const Vec3& x) {
        return Vec3(1 + 0.2 * std::sin(x.z()) * std::cos(2 * x.x()),
                    0.1 * std::sin(x.x()) * std::sin(x.y()), 0.1 * std::cos(x.x() + x.z()));
      });
    for (int s = how.first; s < how.last; ++s) {
      flow.step();
      r.breakdowns += !flow.poisson_report().cg_breakdown.empty();
    }
    r.largest_divergence = flow.largest_divergence();
    r.on_gmres = flow.pressure_solve_on_gmres();
    for (int c = 0; c < 3; ++c) {
      const PetscScalar* values;
      PetscInt n;
      VecGetLocalSize(flow.velocity(c), &n);
      VecGetArrayRead(flow.velocity(c), &values);
      r.velocity[c].assign(values, values + n);
      VecRestoreArrayRead(flow.velocity(c), &values);
    }
    if (!how.checkpoint.empty()) {
      Hdf5Writer h5(how.checkpoint, grid.comm());
      flow.write_state(h5);
      h5.close();
    }
  }
  for (const char* option :
       {"-poisson_solver", "-poisson_ksp_rtol", "-poisson_pc_hypre_boomeramg_relax_type_all",
        "-poisson_pc_hypre_boomeramg_outer_relax_weight_all"})
    PetscOptionsClearValue(nullptr, option);
  return r;
}

// A CG breakdown in the pressure solve does not stop the run (flow/krylov_solve.hpp): GMRES redoes
// that step's solve and every later one, and the flow is the one CG gives with a definite
// preconditioner, to the solvers' tolerance.
TEST_F(FlowTest, PressureSolveGoesOnByGmresWhereCgBreaksDown) {
  const DuctRun reference = duct_steps({}), recovered = duct_steps({.indefinite = true});
  EXPECT_EQ(reference.breakdowns, 0);
  EXPECT_FALSE(reference.on_gmres);
  EXPECT_EQ(recovered.breakdowns, 1);  // reported once: GMRES solves the later steps
  EXPECT_TRUE(recovered.on_gmres);
  const double largest = test::largest_difference(reference.velocity, recovered.velocity);
  std::printf(
      "duct: GMRES after CG's breakdown against CG: largest velocity difference %.2e, "
      "|div u| %.1e\n",
      largest, recovered.largest_divergence);
  EXPECT_LT(largest, 1e-9);  // O(1) velocity, both pressure solves at rtol 1e-10 (7.6e-12)
  EXPECT_LT(recovered.largest_divergence, 1e-9);
}

// A checkpoint says that CG broke down, so that the resumed run goes on with GMRES and continues
// the uninterrupted one bit for bit (a run that went back to CG would break down again, or solve
// to another iterate). A warm start from it is a run of its own and starts on CG.
TEST_F(FlowTest, ResumedRunKeepsTheGmresFallbackAndAWarmStartDoesNot) {
  const auto file = std::filesystem::temp_directory_path() / "shapeflow_duct_fallback.h5";
  const DuctRun whole = duct_steps({.indefinite = true});
  const DuctRun before = duct_steps({.indefinite = true, .last = 3, .checkpoint = file});
  ASSERT_EQ(before.breakdowns, 1);
  const DuctRun resumed = duct_steps(
      {.indefinite = true, .first = 3, .from = DuctSteps::From::checkpoint, .resume = file});
  EXPECT_EQ(resumed.breakdowns, 0);
  EXPECT_TRUE(resumed.on_gmres);
  EXPECT_EQ(test::largest_difference(whole.velocity, resumed.velocity), 0.0);
  // Started warm with the definite smoother, the run's pressure solve is CG and stays so.
  const DuctRun warm =
      duct_steps({.first = 3, .from = DuctSteps::From::warm_start, .resume = file});
  EXPECT_EQ(warm.breakdowns, 0);
  EXPECT_FALSE(warm.on_gmres);
  std::filesystem::remove(file);
}

TEST(Boundaries, RefuseOneSidedPeriodicityAndMovingWallNormals) {
  Boundaries b = Boundaries::all_periodic();
  b.side[0][1] = BoundaryCondition::wall();
  EXPECT_THROW(b.validate(), InputError);
  b = Boundaries::all_periodic();
  b.side[1][0] = BoundaryCondition::wall(Vec3(0, 1, 0));
  b.side[1][1] = BoundaryCondition::wall();
  EXPECT_THROW(b.validate(), InputError);
  EXPECT_THROW(boundary_kind("wal"), InputError);
}

}  // namespace
}  // namespace shapeflow::flow
