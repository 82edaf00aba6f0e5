// coupling/point_particle_coupling: the Euler-Lagrange time loop (issue 7). Two-way coupling
// conserves the momentum of fluid and particles together to rounding (Newton's third law through
// the whole loop: sub-steps, spreading, the fluid's step), on one rank and on two; a heavy sphere
// released in a uniform stream relaxes as the drag law says, with the first-order error of the
// explicit drag shrinking in proportion to the sub-step; one-way particles pass through each
// other and four-way ones collide.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/shapes/primitives.hpp"
#include "correlations/correlation.hpp"
#include "correlations/voidage/voidage_law.hpp"
#include "coupling/forces/correlation_loads.hpp"
#include "coupling/point_particle_coupling.hpp"
#include "flow/field_access.hpp"
#include "tests/coupling/coupling_fixtures.hpp"

namespace shapeflow::coupling {
namespace {

constexpr double rho_f = 1.2, nu = 1e-4;  // a viscous gas: particle Re about 1
constexpr double d = 1e-3, rho_p = 1000;

flow::StaggeredGrid periodic_box(int n) {
  return flow::StaggeredGrid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 0.02, n, true), flow::Axis::uniform(0, 0.02, n, true),
       flow::Axis::uniform(0, 0.02, n, true)},
      flow::Boundaries::all_periodic());
}

// Spheres of diameter d and density rho_p on every rank (the same), each rank keeping its own.
std::unique_ptr<dem::DemSystem> spheres(const flow::StaggeredGrid& grid, double dt, bool collisions,
                                        const std::vector<Vec3>& x, const std::vector<Vec3>& v) {
  return test::sphere_system(grid, d, rho_p, dt, collisions, x, v);
}

std::vector<std::shared_ptr<const HydrodynamicModel>> sphere_model(const std::string& source) {
  return {std::make_shared<CorrelationLoads>(correlations::open_correlation(source),
                                             PointParticleShape{.d_eq = d},
                                             FluidProperties{rho_f, rho_f * nu}, false)};
}

Vec3 fluid_momentum(const flow::NavierStokes& flow) {
  const flow::StaggeredGrid& g = flow.grid();
  return rho_f * flow.mean_velocity() * g.axis(0).length() * g.axis(1).length() *
         g.axis(2).length();
}

TEST(PointParticleCoupling, TwoWayConservesTheMomentumOfFluidAndParticles) {
  const auto grid = periodic_box(12);
  flow::FlowSettings settings;
  settings.viscosity = nu;
  settings.time_step = 2e-3;
  // The explicit viscous term: no Krylov tolerance in the momentum balance, only rounding.
  settings.viscous = flow::FlowSettings::Viscous::explicit_ab2;
  CoupledFlow flow(grid, settings);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(0.001, 0.019), w(-0.1, 0.1);
  std::vector<Vec3> x, v;
  for (int n = 0; n < 40; ++n) {
    x.emplace_back(u(random), u(random), u(random));
    v.emplace_back(0.3 + w(random), w(random), w(random));
  }
  auto dem = spheres(grid, settings.time_step / 4, false, x, v);
  PointParticleCoupling coupling(flow, *dem, sphere_model("schiller-naumann"),
                                 CouplingMode::two_way, make_interpolation("triquadratic"), rho_f,
                                 0.0);
  ASSERT_EQ(coupling.sub_steps(), 4);
  const Vec3 start = dem->energies().momentum + fluid_momentum(flow);
  for (int n = 0; n < 20; ++n) coupling.step();
  const Vec3 particles = dem->energies().momentum, fluid = fluid_momentum(flow);
  const double drift = (particles + fluid - start).norm() / start.norm();
  std::printf("the fluid took %.3g of the particles' momentum; fluid + particles drift %.2e\n",
              fluid.x() / start.x(), drift);
  EXPECT_GT(fluid.x(), 0.05 * start.x());  // the particles did push the fluid
  EXPECT_LT(drift, 1e-12);                 // Newton's third law to rounding
}

// du/dt = (U - u) / tau (1 + 0.15 Re^0.687), Re = |U - u| d / nu: Schiller-Naumann's drag on a
// sphere of Stokes time tau = rho_p d^2 / (18 rho_f nu), integrated by RK4 in fine steps.
double schiller_naumann_velocity(double stream, double tau, double t) {
  auto rate = [&](double u) {
    const double re = std::abs(stream - u) * d / nu;
    return (stream - u) / tau * (1 + 0.15 * std::pow(re, 0.687));
  };
  double u = 0;
  const int n = 20000;
  const double h = t / n;
  for (int k = 0; k < n; ++k) {
    const double k1 = rate(u), k2 = rate(u + h / 2 * k1), k3 = rate(u + h / 2 * k2),
                 k4 = rate(u + h * k3);
    u += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return u;
}

TEST(PointParticleCoupling, ReleasedSphereRelaxesToTheStreamAtFirstOrderInTheSubStep) {
  const auto grid = periodic_box(8);
  const double tau = rho_p * d * d / (18 * rho_f * nu);  // 0.463 s
  const double stream = 0.05;                            // Re at most 0.5
  flow::FlowSettings settings;
  settings.viscosity = nu;
  settings.time_step = tau / 5;
  const double exact = schiller_naumann_velocity(stream, tau, tau);
  std::vector<double> errors;
  for (int sub : {2, 4, 8}) {  // 10, 20, 40 steps per Stokes time
    CoupledFlow flow(grid, settings);
    flow.set_velocity([&](const Vec3&) { return Vec3(stream, 0, 0); });  // uniform: it stays so
    auto dem =
        spheres(grid, settings.time_step / sub, false, {Vec3(0.01, 0.01, 0.01)}, {Vec3::Zero()});
    PointParticleCoupling coupling(flow, *dem, sphere_model("schiller-naumann"),
                                   CouplingMode::one_way, make_interpolation("triquadratic"), rho_f,
                                   0.0);
    for (int n = 0; n < 5; ++n) coupling.step();
    const double velocity = dem->energies().momentum.x() / (rho_p * pi * d * d * d / 6);
    errors.push_back(std::abs(velocity - exact) / stream);
  }
  const double order_1 = std::log2(errors[0] / errors[1]),
               order_2 = std::log2(errors[1] / errors[2]);
  std::printf(
      "u(tau) against the drag law, 10 / 20 / 40 steps per tau: %.3g %.3g %.3g of U, "
      "orders %.2f %.2f\n",
      errors[0], errors[1], errors[2], order_1, order_2);
  // Explicit Euler on the drag: error about (dt / 2 tau) e^-1 U, 0.01 U at 20 steps per tau.
  EXPECT_NEAR(order_1, 1.0, 0.15);
  EXPECT_NEAR(order_2, 1.0, 0.15);
  EXPECT_LT(errors[2], 0.006);
}

TEST(PointParticleCoupling, OneWayParticlesPassThroughEachOtherAndFourWayOnesCollide) {
  const auto grid = periodic_box(8);
  flow::FlowSettings settings;
  settings.viscosity = nu;
  settings.time_step = 1e-3;
  for (const bool collide : {false, true}) {
    CoupledFlow flow(grid, settings);
    // Two spheres 2 d apart closing at 0.2 m/s: they meet within 5 ms.
    auto dem = spheres(grid, settings.time_step / 20, collide,
                       {Vec3(0.009, 0.01, 0.01), Vec3(0.011, 0.01, 0.01)},
                       {Vec3(0.1, 0, 0), Vec3(-0.1, 0, 0)});
    PointParticleCoupling coupling(flow, *dem, {nullptr},
                                   collide ? CouplingMode::four_way : CouplingMode::one_way,
                                   make_interpolation("trilinear"), rho_f, 0.0);
    for (int n = 0; n < 20; ++n) coupling.step();
    double first_velocity = 0;
    int owner = 0;
    for (std::size_t i = 0; i < dem->particles.size(); ++i)
      if (dem->particles.id[i] == 0) {
        first_velocity = dem->particles.velocity[i].x();
        owner = 1;
      }
    MPI_Allreduce(MPI_IN_PLACE, &first_velocity, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &owner, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    ASSERT_EQ(owner, 1);
    if (collide)
      EXPECT_LT(first_velocity, -0.05);  // rebounded (restitution 0.9)
    else
      EXPECT_DOUBLE_EQ(first_velocity, 0.1);  // untouched
  }
}

// A fluidizing bed (volume-averaged, four-way: the void fraction, the voidage at the particles,
// the semi-implicit drag and the collisions all cross the ranks' boundary) split over the ranks
// against the same bed on each rank alone (MPI_COMM_SELF).
struct BedRun {
  std::unique_ptr<flow::StaggeredGrid> grid;
  std::unique_ptr<CoupledFlow> flow;
  std::vector<Vec3> positions;  // by id, on every rank of the grid
};

using Model = flow::NavierStokes::VolumeAveragedModel;

// 150 spheres of 1.5 mm at random, 2.2 mm apart at least (a fifth of the space).
std::vector<Vec3> random_bed(unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> across(0.001, 0.015), up(0.001, 0.020);
  std::vector<Vec3> x;
  while (x.size() < 150) {
    const Vec3 p(across(random), up(random), across(random));
    bool free = true;
    for (const Vec3& q : x) free &= (p - q).norm() > 2.2e-3;
    if (free) x.push_back(p);
  }
  return x;
}

BedRun bed_run(MPI_Comm comm, const std::vector<Vec3>& x, test::MomentumForm form) {
  flow::Boundaries sides = flow::Boundaries::all_periodic();
  sides.side[1][0] = flow::BoundaryCondition::inflow(Vec3(0, 1.0, 0));
  sides.side[1][1] = flow::BoundaryCondition::outflow(Vec3(0, 1.0, 0));
  BedRun run;
  run.grid = std::make_unique<flow::StaggeredGrid>(
      comm,
      std::array<flow::Axis, 3>{flow::Axis::uniform(0, 0.016, 8, true),
                                flow::Axis::uniform(0, 0.032, 16, false),
                                flow::Axis::uniform(0, 0.016, 8, true)},
      sides);
  const flow::StaggeredGrid& grid = *run.grid;
  flow::FlowSettings settings;
  settings.viscosity = 1.5e-5;
  settings.time_step = 2e-4;
  settings.body_force = Vec3(0, -9.81, 0);
  settings.upwinding = 0.5;
  run.flow = std::make_unique<CoupledFlow>(grid, settings);
  CoupledFlow& flow = *run.flow;
  flow.set_velocity([](const Vec3&) { return Vec3(0, 1.0, 0); });
  const dem::Domain domain = test::box_of(grid);
  auto dem =
      test::sphere_system(grid, 1.5e-3, 1150, settings.time_step / 10, true, x,
                          std::vector<Vec3>(x.size(), Vec3::Zero()), Vec3(0, -9.81, 0),
                          dem::box_walls(domain.lower, domain.upper, {true, false, true}, 0));
  std::vector<std::shared_ptr<const HydrodynamicModel>> models{std::make_shared<CorrelationLoads>(
      correlations::open_correlation("schiller-naumann"), PointParticleShape{.d_eq = 1.5e-3},
      FluidProperties{1.2, 1.8e-5}, false, correlations::make_voidage_law("di-felice1994"))};
  PointParticleCoupling coupling(flow, *dem, models, CouplingMode::four_way,
                                 make_interpolation("trilinear"), 1.2, 0.0);
  coupling.enable_volume_averaging({.kernel_half_width = 0.004,
                                    .minimum_voidage = 0.2,
                                    .model = form.model,
                                    .pressure_force = form.pressure_force});
  for (int n = 0; n < 25; ++n) coupling.step();
  run.positions.assign(x.size(), Vec3::Zero());  // summed over the grid's ranks
  for (std::size_t i = 0; i < dem->particles.size(); ++i)
    run.positions[std::size_t(dem->particles.id[i])] = dem->particles.position[i];
  MPI_Allreduce(MPI_IN_PLACE, run.positions.data(), int(3 * x.size()), MPI_DOUBLE, MPI_SUM, comm);
  return run;
}

// Zhou et al. 2010's model A (its pressure-gradient force interpolated, and through the kernel:
// coupling/kernel_pressure_gradient.hpp) and model B.
class VolumeAveragedBed : public testing::TestWithParam<test::MomentumForm> {};

TEST_P(VolumeAveragedBed, FourWayIsTheSameOnEveryNumberOfRanks) {
  PetscOptionsSetValue(nullptr, "-poisson_ksp_rtol", "1e-10");
  const std::vector<Vec3> x = random_bed(2);
  const BedRun split = bed_run(MPI_COMM_WORLD, x, GetParam()),
               alone = bed_run(MPI_COMM_SELF, x, GetParam());
  PetscOptionsClearValue(nullptr, "-poisson_ksp_rtol");
  const auto &split_x = split.positions, &alone_x = alone.positions;
  double moved = 0, apart = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    moved = std::max(moved, (alone_x[i] - x[i]).norm());
    apart = std::max(apart, (split_x[i] - alone_x[i]).norm());
  }
  // The split field against the whole one, on this rank's unknowns.
  double worst = 0, scale = 0;
  const flow::IndexRange& o = split.grid->owned();
  for (int c = 0; c < 3; ++c) {
    const flow::OwnedField a(split.grid->dm(), split.flow->velocity(c));
    const flow::OwnedField b(alone.grid->dm(), alone.flow->velocity(c));
    for (int k = o.begin[2]; k < o.end[2]; ++k)
      for (int j = o.begin[1]; j < o.end[1]; ++j)
        for (int i = o.begin[0]; i < o.end[0]; ++i) {
          worst = std::max(worst, std::abs(a(i, j, k) - b(i, j, k)));
          scale = std::max(scale, std::abs(b(i, j, k)));
        }
  }
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &scale, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  std::printf(
      "bed of 150, model %s: particles moved up to %.2e m, split and whole apart by %.1e m; the "
      "gas by %.1e of %.2f m/s; continuity residual %.1e 1/s\n",
      GetParam().name().c_str(), moved, apart, worst, scale,
      split.flow->largest_continuity_residual());
  EXPECT_GT(moved, 1e-5);           // the bed did move
  EXPECT_LT(apart, 1e-9 * 1.5e-3);  // to the pressure solve's tolerance
  EXPECT_LT(worst, 1e-8 * scale);
  // The volume-averaged continuity holds to the pressure solve's tolerance in either form.
  EXPECT_LT(split.flow->largest_continuity_residual(), 1e-6 * scale / 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Models, VolumeAveragedBed,
                         testing::Values(test::MomentumForm{Model::a}, test::MomentumForm{Model::b},
                                         test::MomentumForm{Model::a, PressureForce::kernel}),
                         [](const auto& info) { return info.param.name(); });

// The two forms differ where the flow is not uniform: the switch reaches the run (the particles'
// paths part), and model B keeps the same bed (the particles' largest displacement within a
// quarter of model A's).
TEST(VolumeAveragedBedModels, ModelBMovesTheBedDifferentlyButAlike) {
  const std::vector<Vec3> x = random_bed(3);
  const BedRun a = bed_run(MPI_COMM_WORLD, x, {Model::a}),
               b = bed_run(MPI_COMM_WORLD, x, {Model::b});
  double moved_a = 0, moved_b = 0, apart = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    moved_a = std::max(moved_a, (a.positions[i] - x[i]).norm());
    moved_b = std::max(moved_b, (b.positions[i] - x[i]).norm());
    apart = std::max(apart, (a.positions[i] - b.positions[i]).norm());
  }
  std::printf("moved up to %.3e m (A), %.3e m (B); A and B apart by up to %.2e m\n", moved_a,
              moved_b, apart);
  EXPECT_GT(apart, 1e-9);
  EXPECT_NEAR(moved_b, moved_a, 0.25 * moved_a);
}

TEST(PointParticleCoupling, RefusesADemStepThatDoesNotDivideTheFluidsOrAMismatchedMode) {
  const auto grid = periodic_box(8);
  flow::FlowSettings settings;
  settings.viscosity = nu;
  settings.time_step = 1e-3;
  CoupledFlow flow(grid, settings);
  auto uneven = spheres(grid, 0.3e-3, false, {}, {});
  EXPECT_THROW(PointParticleCoupling(flow, *uneven, {nullptr}, CouplingMode::one_way,
                                     make_interpolation("trilinear"), rho_f, 0.0),
               Error);
  auto colliding = spheres(grid, 0.5e-3, true, {}, {});
  EXPECT_THROW(PointParticleCoupling(flow, *colliding, {nullptr}, CouplingMode::one_way,
                                     make_interpolation("trilinear"), rho_f, 0.0),
               Error);
}

}  // namespace
}  // namespace shapeflow::coupling
