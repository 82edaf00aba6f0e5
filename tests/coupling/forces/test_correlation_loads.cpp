// coupling/forces/correlation_loads: the paper's eqs 10 to 14 and eq 2's pressure-gradient force
// against exact solutions (Stokes drag and rotation of a sphere, Archimedes) and the design's
// conventions (lift in the plane of the stream and the axis, the pitching torque turning a
// prolate spheroid broadside); among other particles, the voidage laws' drag and Ergun's pressure
// drop through a fixed bed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "correlations/correlation.hpp"
#include "coupling/forces/correlation_loads.hpp"

namespace shapeflow::coupling {
namespace {

const FluidProperties air{.density = 1.2, .viscosity = 1.8e-5};

std::shared_ptr<const correlations::Correlation> source(const std::string& name) {
  return correlations::open_correlation(name);
}

TEST(CorrelationLoads, SphereDragIsSchillerNaumannAndStokesInTheLimit) {
  const double d = 1e-4;
  const CorrelationLoads model(source("schiller-naumann"), {.d_eq = d}, air);
  correlations::RangeCounters counters;
  FluidAtParticle fluid;
  fluid.velocity = Vec3(0.01, 0.002, -0.003);
  ParticleMotion particle;
  particle.velocity = Vec3(-0.002, 0, 0);
  const HydrodynamicLoads l = model.loads(fluid, particle, counters);
  const Vec3 u = fluid.velocity - particle.velocity;
  const double re = air.density * u.norm() * d / air.viscosity;
  EXPECT_NEAR(l.re, re, 1e-12 * re);
  // Stokes' drag 3 pi mu d u (Stokes 1851) times Schiller-Naumann's 1 + 0.15 Re^0.687.
  const Vec3 expected = 3 * pi * air.viscosity * d * u * (1 + 0.15 * std::pow(re, 0.687));
  EXPECT_LT((l.drag - expected).norm(), 1e-12 * expected.norm());
  // Within 3% of Stokes at Re = 0.08, where the correction 0.15 Re^0.687 is 2.6%.
  EXPECT_LT((l.drag - 3 * pi * air.viscosity * d * u).norm(), 0.03 * expected.norm());
  EXPECT_LT(l.lift.norm(), 1e-15);  // a sphere has no lift
  EXPECT_LT(l.pitching.norm(), 1e-20);
  EXPECT_EQ(counters.below + counters.above, 0u);
}

TEST(CorrelationLoads, BelowTheRangeForceStaysLinearInTheVelocity) {
  // Clift-Grace-Weber starts at Re = 0.01: below it the Stokes scaling keeps F proportional to u
  // (RangeGuard), and the evaluation is counted.
  const double d = 1e-5;
  const CorrelationLoads model(source("clift-grace-weber"), {.d_eq = d}, air);
  correlations::RangeCounters counters;
  FluidAtParticle slow, slower;
  slow.velocity = Vec3(0.01, 0, 0);  // Re = 0.0067
  slower.velocity = Vec3(0.001, 0, 0);
  const Vec3 f1 = model.loads(slow, {}, counters).drag, f2 = model.loads(slower, {}, counters).drag;
  EXPECT_NEAR(f1.x() / f2.x(), 10.0, 1e-9);
  EXPECT_EQ(counters.below, 2u);
}

TEST(CorrelationLoads, LiftLiesInThePlaneOfStreamAndAxisAndThePitchingTorqueTurnsItBroadside) {
  const double d = 2e-3;
  const auto zastawny = source("zastawny2012/ellipsoid-ar2.5");
  const CorrelationLoads model(zastawny, {.d_eq = d}, air, false);  // no C_R published
  correlations::RangeCounters counters;
  FluidAtParticle fluid;
  fluid.velocity = Vec3(0.5, 0, 0);  // Re = 67
  ParticleMotion particle;
  // The symmetry axis (body z) at 30 degrees to the stream, in the x-z plane.
  particle.orientation = Quat(Eigen::AngleAxisd(pi / 3, Vec3::UnitY()));
  const Vec3 axis = particle.orientation * Vec3::UnitZ();
  ASSERT_NEAR(std::acos(axis.normalized().x()), pi / 6, 1e-12);
  const HydrodynamicLoads l = model.loads(fluid, particle, counters);
  EXPECT_NEAR(l.phi, pi / 6, 1e-12);
  const correlations::Coefficients c = zastawny->at(l.re, pi / 6);
  const double q = 0.5 * air.density * 0.25, area = pi * d * d / 4;
  EXPECT_NEAR(l.drag.x(), c.cd * q * area, 1e-12 * c.cd * q * area);
  EXPECT_NEAR(l.lift.norm(), c.cl * q * area, 1e-12 * c.cl * q * area);
  EXPECT_NEAR(l.lift.dot(fluid.velocity), 0, 1e-15);              // across the stream
  EXPECT_NEAR(l.lift.dot(fluid.velocity.cross(axis)), 0, 1e-15);  // in the plane of u and a
  EXPECT_NEAR(l.pitching.norm(), c.ct * q * pi * d * d * d / 8,
              1e-12 * c.ct * q * pi * d * d * d / 8);
  // A small turn about the torque raises the angle of attack: towards broadside.
  const Vec3 turned = Eigen::AngleAxisd(1e-3, l.pitching.normalized()) * axis;
  EXPECT_GT(std::acos(std::abs(turned.normalized().x())), pi / 6 + 5e-4);
  // The same holds with the axis reversed (a body symmetric end to end).
  particle.orientation = particle.orientation * Quat(Eigen::AngleAxisd(pi, Vec3::UnitX()));
  const HydrodynamicLoads r = model.loads(fluid, particle, counters);
  EXPECT_LT((r.lift - l.lift).norm(), 1e-12 * l.lift.norm());
  const Vec3 reversed = particle.orientation * Vec3::UnitZ();
  const Vec3 turned_back = Eigen::AngleAxisd(1e-3, r.pitching.normalized()) * reversed;
  EXPECT_GT(std::acos(std::abs(turned_back.normalized().x())), pi / 6 + 5e-4);
}

TEST(CorrelationLoads, RotatingSphereFeelsStokesTorqueAndNoneWhenItTurnsWithTheFluid) {
  const double d = 1e-4, a = d / 2;
  const CorrelationLoads model(source("clift-grace-weber"), {.d_eq = d}, air);
  correlations::RangeCounters counters;
  ParticleMotion particle;
  particle.angular_velocity = Vec3(0, 0, 2.0);  // Re_R = 1.3e-3
  const HydrodynamicLoads l = model.loads({}, particle, counters);
  // Kirchhoff / Lamb: T = -8 pi mu a^3 omega for a sphere turning in fluid at rest (creeping).
  const Vec3 stokes = -8 * pi * air.viscosity * a * a * a * particle.angular_velocity;
  EXPECT_LT((l.rotational - stokes).norm(), 0.01 * stokes.norm()) << l.rotational.transpose();
  // In a solid-body rotation of angular velocity W (vorticity 2W), a sphere turning at W feels
  // no torque (eq 14: Omega = curl u / 2 - omega_p = 0).
  FluidAtParticle fluid;
  fluid.vorticity = 2 * particle.angular_velocity;
  EXPECT_LT(model.loads(fluid, particle, counters).rotational.norm(), 1e-30);
}

TEST(CorrelationLoads, HydrostaticPressureGivesArchimedesUpthrust) {
  const double d = 1e-3;
  const CorrelationLoads model(source("schiller-naumann"), {.d_eq = d}, air);
  correlations::RangeCounters counters;
  FluidAtParticle fluid;
  const Vec3 g(0, 0, -9.81);
  fluid.pressure_gradient = air.density * g;  // dp/dz = -rho g
  const Vec3 f = model.loads(fluid, {}, counters).pressure;
  const Vec3 archimedes = -air.density * (pi * d * d * d / 6) * g;
  EXPECT_LT((f - archimedes).norm(), 1e-15 * archimedes.norm());
  EXPECT_GT(f.z(), 0);
}

TEST(CorrelationLoads, ASourceWithoutRotationIsRefusedWhenTheTorqueIsAskedFor) {
  EXPECT_THROW(CorrelationLoads(source("zastawny2012/ellipsoid-ar2.5"), {.d_eq = 1e-3}, air),
               InputError);
  EXPECT_NO_THROW(
      CorrelationLoads(source("zastawny2012/ellipsoid-ar2.5"), {.d_eq = 1e-3}, air, false));
}

TEST(CorrelationLoads, NoRelativeMotionNoLoads) {
  const CorrelationLoads model(source("clift-grace-weber"), {.d_eq = 1e-3}, air);
  correlations::RangeCounters counters;
  FluidAtParticle fluid;
  fluid.velocity = Vec3(1, 2, 3);
  ParticleMotion particle;
  particle.velocity = fluid.velocity;
  const HydrodynamicLoads l = model.loads(fluid, particle, counters);
  EXPECT_EQ(l.force().norm(), 0.0);
  EXPECT_EQ(l.torque().norm(), 0.0);
}

}  // namespace
}  // namespace shapeflow::coupling

namespace shapeflow::coupling {
namespace {

// Among other particles: the voidage law's drag (correlations/voidage/), against the laws' own
// definitions and Ergun's pressure drop.
std::shared_ptr<const correlations::VoidageLaw> law(const std::string& name) {
  return correlations::make_voidage_law(name);
}

HydrodynamicLoads dense_loads(const CorrelationLoads& model, double voidage, const Vec3& slip,
                              const Quat& q = Quat::Identity()) {
  correlations::RangeCounters counters;
  FluidAtParticle fluid;
  fluid.velocity = slip;
  fluid.voidage = voidage;
  ParticleMotion particle;
  particle.orientation = q;
  return model.loads(fluid, particle, counters);
}

TEST(CorrelationLoads, DenseSphereDragIsTheVoidageLaw) {
  // Tenneti's isolated limit is Schiller-Naumann: with that sphere correlation the drag is
  // 3 pi mu d U_s F_T(eps, Re_s) exactly.
  const double d = 1e-3;
  const CorrelationLoads model(source("schiller-naumann"), {.d_eq = d}, air, true,
                               law("tenneti2011"));
  for (double eps : {0.45, 0.7, 0.95}) {
    const Vec3 slip(0.3, 0.05, -0.1);
    const HydrodynamicLoads l = dense_loads(model, eps, slip);
    const double re_s = air.density * eps * slip.norm() * d / air.viscosity;
    const Vec3 expected =
        3 * pi * air.viscosity * d * eps * slip * law("tenneti2011")->normalised_drag(eps, re_s);
    EXPECT_LT((l.drag - expected).norm(), 1e-12 * expected.norm()) << eps;
  }
}

TEST(CorrelationLoads, FixedBedOfSpheresGivesErgunsPressureDrop) {
  // -dp/dx eps = n F_d in a fixed bed (no wall friction): Ergun 1952 to rounding.
  const double d = 1.5e-3, eps = 0.42, superficial = 0.4, phi = 1 - eps;
  const CorrelationLoads model(source("schiller-naumann"), {.d_eq = d}, air, true,
                               law("ergun-wen-yu"));
  // The law's isolated limit is Schiller-Naumann too: C_D(Re_s) cancels against it.
  const HydrodynamicLoads l = dense_loads(model, eps, Vec3(superficial / eps, 0, 0));
  const double n = phi / (pi * d * d * d / 6), mu = air.viscosity, rho = air.density;
  const double ergun = 150 * mu * phi * phi * superficial / (eps * eps * eps * d * d) +
                       1.75 * rho * phi * superficial * superficial / (eps * eps * eps * d);
  std::printf("fixed bed eps = %.2f, U = %.2f m/s: n F_d / eps = %.6g Pa/m, Ergun %.6g Pa/m\n", eps,
              superficial, n * l.drag.x() / eps, ergun);
  EXPECT_NEAR(n * l.drag.x() / eps, ergun, 1e-12 * ergun);
}

TEST(CorrelationLoads, DenseSpheroidKeepsItsAngleDependenceAndAloneIsUnchanged) {
  const CorrelationLoads dense(source("zastawny2012/ellipsoid-ar2.5"), {.d_eq = 2e-3}, air, false,
                               law("di-felice1994"));
  const CorrelationLoads alone(source("zastawny2012/ellipsoid-ar2.5"), {.d_eq = 2e-3}, air, false);
  const Vec3 slip(0, 0, 0.5);
  const Quat broadside(Eigen::AngleAxisd(pi / 2, Vec3::UnitX()));
  // Broadside over end-on at eps = 0.6 is the single particle's ratio at U_s = 0.6 u.
  const double ratio = dense_loads(dense, 0.6, slip, broadside).drag.norm() /
                       dense_loads(dense, 0.6, slip).drag.norm();
  const double single = dense_loads(alone, 1, 0.6 * slip, broadside).drag.norm() /
                        dense_loads(alone, 1, 0.6 * slip).drag.norm();
  EXPECT_NEAR(ratio, single, 1e-12 * single);
  EXPECT_GT(ratio, 1.2);  // a spheroid broadside feels more drag
  // At eps = 1 the law changes nothing; lift and pitching torque are the single particle's.
  const Quat tilted(Eigen::AngleAxisd(pi / 4, Vec3::UnitX()));
  const HydrodynamicLoads a = dense_loads(dense, 1, slip, tilted),
                          b = dense_loads(alone, 1, slip, tilted),
                          c = dense_loads(dense, 0.6, slip, tilted);
  EXPECT_EQ(a.drag, b.drag);
  EXPECT_EQ(c.lift, b.lift);
  EXPECT_EQ(c.pitching, b.pitching);
}

TEST(CorrelationLoads, RefusesAVoidageOutsideZeroToOne) {
  const CorrelationLoads model(source("schiller-naumann"), {.d_eq = 1e-3}, air, true,
                               law("beetstra2007"));
  for (double eps : {0.0, -0.1, 1.2, std::nan("")})
    EXPECT_THROW(dense_loads(model, eps, Vec3(0.1, 0, 0)), Error) << eps;
}

}  // namespace
}  // namespace shapeflow::coupling
