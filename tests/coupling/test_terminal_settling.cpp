// One sphere of the fluidized bed (1.545 mm, 1150 kg/m^3) held up by air from a distributor
// (issue 8: terminal settling within 2% of the drag law). The bed's configuration in small: inflow
// at the bottom, outflow at the top, the coupling volume-averaged and two-way (the particle's
// drag spread back semi-implicitly), gravity on both phases (the fluid's hydrostatic pressure gives
// the buoyancy through the pressure-gradient force). The inflow is the terminal velocity u_t of
// Schiller-Naumann's drag, solved here by bisection from
//   C_D(Re) rho_f/2 u_t^2 pi d^2/4 = (rho_p - rho_f) g pi d^3/6,  C_D = 24/Re (1 + 0.15 Re^0.687),
// so a particle that settles at u_t hovers. Its settling velocity in the coupled run, the inflow
// less its own velocity after three relaxation times, must be u_t within 2%: the particle's own
// disturbance of the fluid it samples (two-way coupling's self-induced velocity) and its own
// volume in the voidage it sees are the errors this measures.
#include <gtest/gtest.h>

#include <cmath>

#include "correlations/correlation.hpp"
#include "correlations/voidage/voidage_law.hpp"
#include "coupling/forces/correlation_loads.hpp"
#include "coupling/point_particle_coupling.hpp"
#include "tests/coupling/coupling_fixtures.hpp"

namespace shapeflow::coupling {
namespace {

constexpr double rho_f = 1.2, mu = 1.8e-5, g = 9.81;  // air
constexpr double d = 1.545e-3, rho_p = 1150;          // references.md: the bed's spheres

double schiller_naumann_terminal_velocity() {
  const double weight = (rho_p - rho_f) * g * pi * d * d * d / 6;
  auto drag = [](double u) {
    const double re = rho_f * u * d / mu;
    return 24 / re * (1 + 0.15 * std::pow(re, 0.687)) * rho_f / 2 * u * u * pi * d * d / 4;
  };
  double low = 0.01, high = 50;
  for (int n = 0; n < 200; ++n)
    ((drag(0.5 * (low + high)) < weight) ? low : high) = 0.5 * (low + high);
  return 0.5 * (low + high);
}

TEST(TerminalSettling, ASphereHeldUpByTheDistributorSettlesAtTheDragLawsVelocity) {
  const double u_t = schiller_naumann_terminal_velocity();  // 6.1 m/s, Re 630
  flow::Boundaries sides = flow::Boundaries::all_periodic();
  sides.side[1][0] = flow::BoundaryCondition::inflow(Vec3(0, u_t, 0));
  sides.side[1][1] = flow::BoundaryCondition::outflow(Vec3(0, u_t, 0));
  const double h = 4e-3;  // cells 2.6 d; the kernel two cells
  const flow::StaggeredGrid grid(
      MPI_COMM_WORLD,
      {flow::Axis::uniform(0, 10 * h, 10, true), flow::Axis::uniform(0, 30 * h, 30, false),
       flow::Axis::uniform(0, 10 * h, 10, true)},
      sides);
  flow::FlowSettings settings;
  settings.viscosity = mu / rho_f;
  // Courant 0.15 at u_t: AB2 with central differences amplifies the shortest waves by about
  // Co^4 / 4 a step, which the viscous term at this cell Reynolds number (1600) outweighs only
  // below Co of about 0.2 (at 0.38 the wake blows up near the outflow after 0.4 s).
  settings.time_step = 1e-4;
  settings.viscous = flow::FlowSettings::Viscous::explicit_ab2;
  settings.body_force = Vec3(0, -g, 0);
  CoupledFlow flow(grid, settings);
  flow.set_velocity([&](const Vec3&) { return Vec3(0, u_t, 0); });
  const Vec3 start(5 * h + 0.3e-3, 10 * h + 0.7e-3, 5 * h - 0.4e-3);  // off the nodes
  auto dem = test::sphere_system(grid, d, rho_p, settings.time_step, false, {start}, {Vec3::Zero()},
                                 Vec3(0, -g, 0));
  std::vector<std::shared_ptr<const HydrodynamicModel>> models{std::make_shared<CorrelationLoads>(
      correlations::open_correlation("schiller-naumann"), PointParticleShape{.d_eq = d},
      FluidProperties{rho_f, mu}, false, correlations::make_voidage_law("di-felice1994"))};
  PointParticleCoupling coupling(flow, *dem, models, CouplingMode::two_way,
                                 make_interpolation("trilinear"), rho_f, 0.0);
  coupling.enable_volume_averaging({.kernel_half_width = 2 * h, .minimum_voidage = 0.2});
  // Linearised drag: the relaxation time m / (dF/du) = 2 m u_t / ((2 - 0.687 s) W), about 0.4 s.
  const double duration = 1.2;
  const int steps = int(std::lround(duration / settings.time_step));
  for (int n = 0; n < steps; ++n) coupling.step();
  Vec3 velocity = Vec3::Zero();
  int owned = int(dem->particles.size());
  if (owned == 1) velocity = dem->particles.velocity[0];
  MPI_Allreduce(MPI_IN_PLACE, velocity.data(), 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &owned, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  ASSERT_EQ(owned, 1);
  const double settling = u_t - velocity.y();
  std::printf(
      "terminal velocity %.4f m/s (Re %.0f); settling in the coupled run %.4f m/s (%+.2f%%), "
      "sideways %.1e m/s, continuity residual %.1e 1/s\n",
      u_t, rho_f * u_t * d / mu, settling, 100 * (settling / u_t - 1),
      velocity.cwiseAbs().x() + velocity.cwiseAbs().z(), flow.largest_continuity_residual());
  EXPECT_NEAR(settling / u_t, 1.0, 0.02);  // issue 8
  EXPECT_LT(flow.largest_continuity_residual(), 1e-6 * u_t / h);
}

}  // namespace
}  // namespace shapeflow::coupling
