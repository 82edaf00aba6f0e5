// The minimum fluidization velocity of a small bed of the fluidized bed's spheres (issue 8: within
// 10% of the Ergun / Wen-Yu estimate), from a pressure drop against velocity sweep, as it is
// measured: 1215 spheres of 1.545 mm, 1150 kg/m^3 poured onto a distributor (16 x 16 mm, periodic
// sideways), settled by the DEM; then air through them at superficial velocities below U_mf (the
// fixed bed's branch, fitted by a U + b U^2) and above it (the fluidized plateau, the bed's weight
// per area). U_mf is where the fitted branch reaches the weight. The pressure drop is the one the
// bed command reports (coupling/bed_statistics.hpp: at the distributor, as each model's
// particles feel the pressure below the lowest cells' centres). The drag is the Ergun/Wen-Yu law,
// so the references are Ergun's equation at the bed's own voidage eps (from its height, as
// experiments measure eps_mf: Kunii & Levenspiel 1991, ch. 3; the height of its mean surface),
//   150 mu (1 - eps)^2 U / (eps^3 d^2) + 1.75 rho (1 - eps) U^2 / (eps^3 d) = (1 - eps) (rho_p -
//   rho) g,
// and Wen & Yu 1966's correlation Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7, which stands for a
// typical eps_mf (about 0.4); both are printed, the first is held to 10%, the second reported.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/shapes/primitives.hpp"
#include "correlations/correlation.hpp"
#include "correlations/voidage/voidage_law.hpp"
#include "coupling/bed_momentum_balance.hpp"
#include "coupling/bed_statistics.hpp"
#include "coupling/forces/correlation_loads.hpp"
#include "coupling/grid_fluid.hpp"
#include "coupling/point_particle_coupling.hpp"
#include "flow/field_access.hpp"
#include "tests/coupling/coupling_fixtures.hpp"

namespace shapeflow::coupling {
namespace {

constexpr double rho_f = 1.2, mu = 1.8e-5, g = 9.81;
constexpr double d = 1.545e-3, rho_p = 1150;
constexpr double h = 2e-3;                        // cells; the kernel two of them
constexpr int across = 8, up = 24;                // 16 x 48 x 16 mm
constexpr int per_row = 9, layers = 15;           // 1215 spheres
constexpr double area = across * h * across * h;  // the distributor's

flow::StaggeredGrid bed_grid(double inflow) {
  return test::upward_column(
      {flow::Axis::uniform(0, across * h, across, true),
       flow::Axis::uniform(0, across * h, across, true), flow::Axis::uniform(0, up * h, up, false)},
      inflow);
}

// Spheres on a loose, shaken lattice, then settled onto the distributor (a wall for the DEM).
std::unique_ptr<dem::DemSystem> poured_bed(const flow::StaggeredGrid& grid, double dt) {
  const dem::Material beads{
      .youngs_modulus = 5e6, .poisson_ratio = 0.33, .restitution = 0.3, .friction = 0.3};
  std::vector<dem::ParticleType> types{dem::make_particle_type("s", Sphere(d / 2), 1, rho_p, 0)};
  dem::DemSettings settings;
  settings.time_step = dt;
  settings.gravity = Vec3(0, 0, -g);
  const dem::Domain domain = test::box_of(grid);
  std::vector<dem::Wall> walls = dem::box_walls(domain.lower, domain.upper, {true, true, false}, 0);
  auto s = std::make_unique<dem::DemSystem>(types, std::vector<dem::Material>{beads}, walls, domain,
                                            dem::make_normal_model("hertz_damped"),
                                            dem::make_rotation_integrator("seelen_2016"), settings);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> shake(-0.05 * d, 0.05 * d);
  const double spacing = across * h / per_row;  // 1.15 d
  std::int64_t id = 0;
  for (int l = 0; l < layers; ++l)
    for (int k = 0; k < per_row; ++k)
      for (int i = 0; i < per_row; ++i) {
        const double sideways = (i + 0.5) * spacing + shake(random);
        const double height = d + l * spacing + shake(random);
        const Vec3 x(sideways, (k + 0.5) * spacing + shake(random), height);
        s->particles.add(id++, 0, x, Vec3::Zero());
      }
  std::array<std::vector<double>, 3> faces;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i <= grid.cells(k); ++i) faces[std::size_t(k)].push_back(grid.axis(k).face(i));
  s->distribute(dem::Decomposition::from_dmda(MPI_COMM_WORLD, grid.dm(), domain, faces));
  s->particles.enable_external_loads();
  s->initialise();
  return s;
}

// The bed's height, its mean surface: twice the mean height of the centres, which lie evenly
// between d/2 and H - d/2 in a packing from the distributor to H. The highest sphere's top is
// also printed; one sphere resting on the surface moves it by up to d (between two pourings of
// this bed it gave voidages of 0.451 and 0.468, and Ergun's U_mf moves 8% with them).
struct BedHeight {
  double mean_surface = 0, highest_top = 0;
};

BedHeight bed_height(const dem::DemSystem& dem) {
  double sums[2] = {0, 0};
  double top = 0;
  for (std::size_t i = 0; i < dem.particles.size(); ++i) {
    sums[0] += dem.particles.position[i].z(), sums[1] += 1;
    top = std::max(top, dem.particles.position[i].z() + d / 2);
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &top, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return {2 * sums[0] / sums[1], top};
}

double voidage_below(double height, int spheres) {
  return 1 - spheres * pi * d * d * d / 6 / (area * height);
}

// The particles' upward force from the gas (less Archimedes' upthrust) per area, in the two
// models' forms of the loads, from one gas field: model A's f_d - V_p grad p, model B's f_d / eps
// (coupling/particle_loads.hpp); in all the bed and in its lowest two cells (4 mm).
struct ForceForms {
  double model_a = 0, model_b = 0, model_a_low = 0, model_b_low = 0;
};

ForceForms force_forms(const CoupledFlow& flow, const dem::DemSystem& dem,
                       const HydrodynamicModel& loads_model, const VoidFraction* kernel) {
  const auto scheme = make_interpolation("trilinear");
  const GridFluid fluid(flow, *scheme, rho_f, flow.voidage());
  std::unique_ptr<KernelPressureGradient> kernel_gradient;  // model A's conservative form
  if (kernel)
    kernel_gradient = std::make_unique<KernelPressureGradient>(flow.grid(), flow.pressure_field(),
                                                               rho_f, *kernel);
  correlations::RangeCounters counters;
  const double upthrust = rho_f * pi * d * d * d / 6 * g;
  double sums[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < dem.particles.size(); ++i) {
    FluidAtParticle at = fluid.at(dem.particles.position[i]);
    if (kernel_gradient)
      at.pressure_gradient = kernel_gradient->at(dem.types()[0], dem.particles.position[i],
                                                 dem.particles.orientation[i]);
    const HydrodynamicLoads l = loads_model.loads(
        at, ParticleMotion{.orientation = dem.particles.orientation[i]}, counters);
    const double a = l.drag.z() + l.pressure.z() - upthrust, b = l.drag.z() / at.voidage;
    sums[0] += a, sums[1] += b;
    if (dem.particles.position[i].z() < 2 * h) sums[2] += a, sums[3] += b;
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 4, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return {sums[0] / area, sums[1] / area, sums[2] / area, sums[3] / area};
}

// One stage's means over its second half: the pressure drop the bed reports, and the gas's share
// of the particles' momentum balance (coupling/bed_momentum_balance.hpp), both per area (Pa);
// and the two force forms at its end.
struct Stage {
  double drop = 0, gas = 0;
  ForceForms forms;
};

using Model = flow::NavierStokes::VolumeAveragedModel;

using Form = test::MomentumForm;

// Runs the bed at superficial velocity U for `duration`.
Stage run_stage(dem::DemSystem& dem, double inflow, double duration, Form form, double weight) {
  const auto grid = bed_grid(inflow);
  flow::FlowSettings settings;
  settings.viscosity = mu / rho_f;
  settings.time_step = 1e-4;
  settings.viscous = flow::FlowSettings::Viscous::explicit_ab2;
  settings.body_force = Vec3(0, 0, -g);
  CoupledFlow flow(grid, settings);
  flow.set_velocity([&](const Vec3&) { return Vec3(0, 0, inflow); });
  const auto loads_model = std::make_shared<CorrelationLoads>(
      correlations::open_correlation("schiller-naumann"), PointParticleShape{.d_eq = d},
      FluidProperties{rho_f, mu}, false, correlations::make_voidage_law("ergun-wen-yu"));
  PointParticleCoupling coupling(flow, dem, {loads_model}, CouplingMode::four_way,
                                 make_interpolation("trilinear"), rho_f, 0.0);
  coupling.enable_volume_averaging({.kernel_half_width = 2 * h,
                                    .minimum_voidage = 0.2,
                                    .model = form.model,
                                    .pressure_force = form.pressure_force});
  BedStatistics bed(grid, rho_f, g, 0.5 * up * h, 0.99);
  bed.set_pressure_force(form.pressure_force);
  const int steps = int(std::lround(duration / settings.time_step));
  const int first_sample = (steps + 1) / 2;  // the second half
  for (int n = 0; n < first_sample; ++n) coupling.step();
  BedMomentumBalance balance(dem, area);  // over the steps whose pressure drops are sampled
  double sum = 0;
  for (int n = first_sample; n < steps; ++n) {
    coupling.step();
    sum += bed.read(flow, dem).pressure_drop;
  }
  return {sum / (steps - first_sample), balance.read(dem, weight).gas,
          force_forms(
              flow, dem, *loads_model,
              form.pressure_force == PressureForce::kernel ? coupling.void_fraction() : nullptr)};
}

// In both of Zhou et al. 2010's momentum forms (their fixed and fluidized beds agree in steady
// uniform flow; the sweep's stages are nearly so), and model A with its pressure-gradient force
// through the kernel.
class MinimumFluidisation : public testing::TestWithParam<Form> {};

TEST_P(MinimumFluidisation, PressureDropSweepGivesErgunsMinimumFluidisationVelocity) {
  const Form form = GetParam();
  const double dem_dt = 1e-5;  // a tenth of the Hertz contact time at 0.3 m/s
  const auto settle_grid = bed_grid(0.1);
  auto dem = poured_bed(settle_grid, dem_dt);
  for (int n = 0; n < 25000; ++n) dem->step();  // 0.25 s: poured and at rest
  const int spheres = layers * per_row * per_row;
  const BedHeight height = bed_height(*dem);
  const double eps = voidage_below(height.mean_surface, spheres);
  const double weight = spheres * (rho_p - rho_f) * pi * d * d * d / 6 * g / area;  // Pa
  const double ke = dem->energies().translational;
  std::printf(
      "settled: height %.2f mm, voidage %.3f (to the highest top, %.2f mm: %.3f), weight %.1f "
      "Pa, kinetic energy %.1e J\n",
      1e3 * height.mean_surface, eps, 1e3 * height.highest_top,
      voidage_below(height.highest_top, spheres), weight, ke);

  // The fixed bed's branch, then the plateau.
  const std::vector<double> fixed{0.15, 0.25, 0.35};
  std::vector<double> drop;
  for (double u : fixed) {
    const Stage stage = run_stage(*dem, u, 0.05, form, weight);
    drop.push_back(stage.drop);
    const ForceForms& f = stage.forms;
    std::printf(
        "U %.2f m/s: dp %.1f Pa (%.4f of the weight); the gas's share of the particles' balance "
        "%.4f; their force in model A's form %.4f, in B's %.4f (in the lowest 4 mm %.4f, %.4f)\n",
        u, stage.drop, stage.drop / weight, stage.gas / weight, f.model_a / weight,
        f.model_b / weight, f.model_a_low / weight, f.model_b_low / weight);
    // Model B's particles receive what the gas loses: its pressure drop from the lowest centres
    // (bed_statistics.cpp) is their force, to the time average's noise (measured 0.0-0.2%); so
    // do model A's with the kernel's pressure force, which conserves the momentum between the
    // phases exactly (coupling/kernel_pressure_gradient.hpp). Model A's particles below the
    // lowest centres feel the pressure gradient interpolated and continued to the distributor
    // (grid_fluid.cpp), where the gas has no momentum equation: their force exceeds the gas's
    // loss, and model A's reading is 2.5% above it (docs/coupling.md, "Models A and B at the
    // distributor"). Printed, not held.
    if (form.model == Model::b || form.pressure_force == PressureForce::kernel) {
      EXPECT_NEAR(stage.drop / stage.gas, 1.0, 0.005);
    }
  }
  // Least squares of dp = a U + b U^2 through the three points.
  double s22 = 0, s23 = 0, s33 = 0, r2 = 0, r3 = 0;
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    const double u = fixed[i];
    s22 += u * u, s23 += u * u * u, s33 += u * u * u * u;
    r2 += u * drop[i], r3 += u * u * drop[i];
  }
  const double det = s22 * s33 - s23 * s23;
  const double a = (r2 * s33 - r3 * s23) / det, b = (s22 * r3 - s23 * r2) / det;
  const double u_mf = (-a + std::sqrt(a * a + 4 * b * weight)) / (2 * b);
  const Stage plateau = run_stage(*dem, 0.8, 0.3, form, weight);
  const double fluidised = plateau.drop;
  std::printf(
      "U 0.80 m/s: dp %.1f Pa (%.4f of the weight); the gas's share of the particles' balance "
      "%.4f\n",
      fluidised, fluidised / weight, plateau.gas / weight);

  // Ergun at the bed's voidage: A U + B U^2 = (1 - eps) (rho_p - rho) g.
  const double A = 150 * mu * (1 - eps) * (1 - eps) / (eps * eps * eps * d * d),
               B = 1.75 * rho_f * (1 - eps) / (eps * eps * eps * d),
               C = (1 - eps) * (rho_p - rho_f) * g;
  const double u_ergun = (-A + std::sqrt(A * A + 4 * B * C)) / (2 * B);
  const double archimedes = d * d * d * rho_f * (rho_p - rho_f) * g / (mu * mu);
  const double u_wen_yu = (std::sqrt(33.7 * 33.7 + 0.0408 * archimedes) - 33.7) * mu / (rho_f * d);
  std::printf(
      "model %s: U_mf %.3f m/s; Ergun at eps %.3f: %.3f m/s (%+.1f%%); Wen-Yu: %.3f m/s "
      "(%+.1f%%)\n",
      form.name().c_str(), u_mf, eps, u_ergun, 100 * (u_mf / u_ergun - 1), u_wen_yu,
      100 * (u_mf / u_wen_yu - 1));
  EXPECT_NEAR(u_mf / u_ergun, 1.0, 0.10);  // issue 8
  // A fluidized bed's pressure drop is its buoyant weight per area (Kunii & Levenspiel 1991, ch.
  // 3), but for the beads the distributor holds: 5%, as in tests/cli/test_bed_validation.cpp.
  EXPECT_NEAR(fluidised / weight, 1.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Models, MinimumFluidisation,
                         testing::Values(Form{Model::a}, Form{Model::b},
                                         Form{Model::a, PressureForce::kernel}),
                         [](const auto& info) { return info.param.name(); });

}  // namespace
}  // namespace shapeflow::coupling
