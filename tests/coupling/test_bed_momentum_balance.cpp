// The particles' momentum balance of a bed (coupling/bed_momentum_balance.hpp): which walls
// carry a particle, and the gas's share as the rest, on single spheres whose loads are known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/shapes/primitives.hpp"
#include "coupling/bed_momentum_balance.hpp"

namespace shapeflow::coupling {
namespace {

constexpr double diameter = 1.5e-3, density = 1150, g = 9.81, dt = 1e-6;
constexpr double width = 0.01, depth = 0.008, area = width * depth;
const double mass = density * pi * std::pow(diameter, 3) / 6;

// One bead in a box of 10 x 8 x 20 mm with walls on all sides, gravity -z.
std::unique_ptr<dem::DemSystem> bead_in_a_box(const Vec3& x) {
  const dem::Material beads{
      .youngs_modulus = 1e7, .poisson_ratio = 0.33, .restitution = 0.5, .friction = 0.8};
  const dem::Domain domain{Vec3::Zero(), Vec3(width, depth, 0.02), {false, false, false}};
  dem::DemSettings settings;
  settings.time_step = dt;
  settings.gravity = Vec3(0, 0, -g);
  auto s = std::make_unique<dem::DemSystem>(
      std::vector<dem::ParticleType>{
          dem::make_particle_type("bead", Sphere(diameter / 2), 1, density, 0)},
      std::vector<dem::Material>{beads},
      dem::box_walls(domain.lower, domain.upper, domain.periodic, 0), domain,
      dem::make_normal_model("hertz_damped"), dem::make_rotation_integrator("seelen_2016"),
      settings);
  s->particles.add(0, 0, x, Vec3::Zero());
  s->particles.enable_external_loads();
  s->initialise();
  return s;
}

void run(dem::DemSystem& dem, double time) {
  for (long n = 0; n < std::lround(time / dt); ++n) dem.step();
}

// Resting on the distributor, the bead's weight is the floor's (statics); nothing is left for
// the gas but rounding.
TEST(BedMomentumBalance, TheFloorCarriesABeadRestingOnIt) {
  auto dem = bead_in_a_box(Vec3(0.005, 0.004, diameter / 2));
  const double weight = mass * g / area;
  run(*dem, 0.01);  // the contact's ringing dies down
  BedMomentumBalance balance(*dem, area);
  run(*dem, 0.02);
  const MomentumBalanceReading r = balance.read(*dem, weight);
  std::printf("floor %.6g Pa (weight %.6g), side walls %.3g, plates %.3g, gas %.3g\n", r.walls.z(),
              weight, r.walls.x(), r.walls.y(), r.gas);
  EXPECT_NEAR(r.walls.z(), weight, 1e-3 * weight);
  EXPECT_EQ(r.walls.x(), 0.0);
  EXPECT_EQ(r.walls.y(), 0.0);
  EXPECT_NEAR(r.gas, 0.0, 1e-3 * weight);
}

// Hovering under an upward load F (the gas's stand-in) the bead accelerates at F/m - g; the
// balance gives F back as the gas's share, to rounding, whatever the weight it is told.
TEST(BedMomentumBalance, TheGasIsTheRestOfTheBalance) {
  auto dem = bead_in_a_box(Vec3(0.005, 0.004, 0.005));
  const double lift = 1.2 * mass * g;
  dem->particles.external_force[0] = Vec3(0, 0, lift);
  const double weight = mass * g / area;
  BedMomentumBalance balance(*dem, area);
  run(*dem, 0.005);
  const MomentumBalanceReading r = balance.read(*dem, weight);
  EXPECT_EQ(r.walls, Vec3::Zero());
  EXPECT_NEAR(r.acceleration, (lift - mass * g) / area, 1e-9 * weight);
  EXPECT_NEAR(r.gas, lift / area, 1e-9 * weight);
}

// Pressed against a side wall (normal x) by a load of twice its weight, a bead rolls down it
// without slipping (friction 0.8 above the 2/7 that rolling needs): the wall's friction brakes it
// by 2/7 m g, so that it falls at 5/7 g (the sphere rolling down a slope of 90 degrees; Kleppner
// & Kolenkow, An Introduction to Mechanics, 2nd ed., ch. 7), and the balance books that friction
// to the walls normal to x. To 0.5% (the tangential spring's ringing).
TEST(BedMomentumBalance, TheSideWallsFrictionIsBookedToThem) {
  auto dem = bead_in_a_box(Vec3(diameter / 2, 0.004, 0.018));
  dem->particles.external_force[0] = Vec3(-2 * mass * g, 0, 0);
  const double weight = mass * g / area;
  run(*dem, 0.005);
  BedMomentumBalance balance(*dem, area);
  run(*dem, 0.03);
  const MomentumBalanceReading r = balance.read(*dem, weight);
  std::printf("side wall %.6g Pa (2/7 of the weight: %.6g), floor %.3g, acceleration %.6g\n",
              r.walls.x(), 2.0 / 7.0 * weight, r.walls.z(), r.acceleration);
  EXPECT_NEAR(r.walls.x(), 2.0 / 7.0 * weight, 0.005 * 2.0 / 7.0 * weight);
  EXPECT_EQ(r.walls.z(), 0.0) << "it has not reached the floor";
  EXPECT_NEAR(r.acceleration, -5.0 / 7.0 * weight, 0.005 * 5.0 / 7.0 * weight);
}

}  // namespace
}  // namespace shapeflow::coupling
