// coupling/forces/jeffery_loads: Jeffery's torque on spheroids in creeping linear flow. The
// resistances against Perrin's (1934) rotational friction coefficients, and the period of the
// orbits in simple shear, 2 pi (lambda + 1/lambda) / shear rate (Jeffery 1922), torque-free and
// with the DEM integrating a particle of small inertia (issue 7: within 1%).
#include <gtest/gtest.h>

#include <cmath>

#include "core/shapes/primitives.hpp"
#include "coupling/forces/jeffery_loads.hpp"
#include "coupling/particle_loads.hpp"
#include "dem/system.hpp"

namespace shapeflow::coupling {
namespace {

// Perrin's friction coefficients for rotation of a spheroid (semi-axes a, a, c) about its axis
// and about an equatorial axis, with his S integral (prolate: log; oblate: arctan).
void perrin(double a, double c, double mu, double& axial, double& transverse) {
  const double s = c > a
                       ? 2 / std::sqrt(c * c - a * a) * std::log((c + std::sqrt(c * c - a * a)) / a)
                       : 2 / std::sqrt(a * a - c * c) * std::atan(std::sqrt(a * a - c * c) / c);
  axial = 32 * pi * mu / 3 * (c * c - a * a) * a * a / (2 * c - a * a * s);
  transverse =
      32 * pi * mu / 3 * (c * c * c * c - a * a * a * a) / ((2 * c * c - a * a) * s - 2 * c);
}

TEST(JefferyLoads, ResistancesArePerrinsAndASpheresInTheLimit) {
  const double mu = 1.8e-5, d = 1e-4;
  for (double lambda : {0.2, 0.5, 2.0, 2.5, 5.0, 10.0}) {
    const JefferyResistance k = jeffery_resistance(d, lambda, mu);
    const double a = 0.5 * d / std::cbrt(lambda);
    double axial, transverse;
    perrin(a, lambda * a, mu, axial, transverse);
    EXPECT_NEAR(k.axial / axial, 1, 1e-9) << lambda;
    EXPECT_NEAR(k.transverse / transverse, 1, 1e-9) << lambda;
  }
  // A sphere: 8 pi mu r^3 about every axis, and no strain coupling; continuous across lambda = 1.
  const double sphere = 8 * pi * mu * std::pow(d / 2, 3);
  for (double lambda : {1.0, 1 + 2e-4, 1 - 2e-4}) {
    const JefferyResistance k = jeffery_resistance(d, lambda, mu);
    EXPECT_NEAR(k.axial / sphere, 1, 2e-4) << lambda;
    EXPECT_NEAR(k.transverse / sphere, 1, 2e-4) << lambda;
  }
  EXPECT_EQ(jeffery_resistance(d, 1.0, mu).beta, 0.0);
}

// Simple shear u = (shear y, 0, 0).
FluidAtParticle simple_shear(double shear) {
  FluidAtParticle f;
  f.velocity_gradient(0, 1) = shear;
  f.vorticity = Vec3(0, 0, -shear);
  return f;
}

// The angle of the axis p in the flow-gradient plane, from y towards x.
double orbit_angle(const Quat& q) {
  const Vec3 p = q * Vec3::UnitZ();
  return std::atan2(p.x(), p.y());
}

TEST(JefferyLoads, TorqueFreeSpheroidsTurnInJefferyOrbits) {
  const double mu = 1.8e-5, d = 1e-4, shear = 10.0;
  for (double lambda : {0.25, 2.5, 5.0}) {
    const JefferyLoads model(nullptr, d, lambda, mu);
    const JefferyResistance k = jeffery_resistance(d, lambda, mu);
    const FluidAtParticle fluid = simple_shear(shear);
    // The torque-free angular velocity: the torque is K (omega_torque_free - omega) per body axis.
    auto omega = [&](const Quat& q) {
      ParticleMotion m;
      m.orientation = q;
      const Vec3 t = q.toRotationMatrix().transpose() * model.torque(fluid, m);
      return Vec3(q * Vec3(t.x() / k.transverse, t.y() / k.transverse, t.z() / k.axial));
    };
    auto rate = [&](const Quat& q) {  // dq/dt = 1/2 (0, omega) q
      const Quat w(0, 0.5 * omega(q).x(), 0.5 * omega(q).y(), 0.5 * omega(q).z());
      return Quat((w * q).coeffs());
    };
    auto add = [](const Quat& q, const Quat& dq, double h) {
      return Quat((q.coeffs() + h * dq.coeffs()).eval());
    };
    // The axis starts along the gradient, in the flow-gradient plane.
    Quat q(Eigen::AngleAxisd(-pi / 2, Vec3::UnitX()));
    const double jeffery = 2 * pi * (lambda + 1 / lambda) / shear;
    const double h = jeffery / 20000;
    double angle = orbit_angle(q), turned = 0, t = 0, period = 0;
    while (period == 0 && t < 2 * jeffery) {
      const Quat k1 = rate(q), k2 = rate(add(q, k1, h / 2)), k3 = rate(add(q, k2, h / 2)),
                 k4 = rate(add(q, k3, h));
      q = Quat(
              (q.coeffs() + h / 6 * (k1.coeffs() + 2 * k2.coeffs() + 2 * k3.coeffs() + k4.coeffs()))
                  .eval())
              .normalized();
      t += h;
      double step = orbit_angle(q) - angle;
      step -= 2 * pi * std::round(step / (2 * pi));
      angle = orbit_angle(q);
      if (turned + step >= 2 * pi) period = t - h * (turned + step - 2 * pi) / step;
      turned += step;
    }
    std::printf("lambda %.2f: period %.6f s, Jeffery %.6f s\n", lambda, period, jeffery);
    EXPECT_NEAR(period / jeffery, 1, 1e-4) << lambda;
  }
}

TEST(JefferyLoads, AnInertialSpheroidInTheDemFollowsJefferysPeriod) {
  // A glass spheroid (d_eq 50 um, lambda 5) at the origin of a simple shear of air, its
  // rotational Stokes number shear x I / K_t about 1e-3: the DEM integrates its rotation under
  // Jeffery's torque; the orbit's period must be Jeffery's within 1% (inertia shifts it by O(St)).
  const double mu = 1.8e-5, d = 50e-6, lambda = 5, rho_p = 2500;
  const dem::ParticleType type =
      dem::make_particle_type("fibre", Spheroid::from_d_eq(d, lambda), 4, rho_p, 0);
  const JefferyResistance k = jeffery_resistance(d, lambda, mu);
  const double tau_r = type.inertia.x() / k.transverse;
  const double shear = 1e-3 / tau_r;
  const dem::Material glass{
      .youngs_modulus = 6e10, .poisson_ratio = 0.25, .restitution = 0.9, .friction = 0.3};
  dem::DemSettings settings;
  settings.time_step = tau_r / 20;
  dem::DemSystem system({type}, {glass}, {},
                        {Vec3::Constant(-1), Vec3::Constant(1), {true, true, true}},
                        dem::make_normal_model("hertz_damped"),
                        dem::make_rotation_integrator("seelen_2016"), settings);
  system.particles.add(0, 0, Vec3::Zero(), Vec3::Zero(),
                       Quat(Eigen::AngleAxisd(-pi / 2, Vec3::UnitX())));
  system.particles.enable_external_loads();
  system.initialise();
  const JefferyLoads model(nullptr, d, lambda, mu);
  const FluidAtParticle fluid = simple_shear(shear);
  correlations::RangeCounters counters;
  const double jeffery = 2 * pi * (lambda + 1 / lambda) / shear;
  double angle = orbit_angle(system.particles.orientation[0]), turned = 0, period = 0;
  while (period == 0 && system.time() < 2 * jeffery) {
    set_hydrodynamic_loads(
        system, {&model}, [&](const Vec3&) { return fluid; }, counters);
    system.step();
    const double now = orbit_angle(system.particles.orientation[0]);
    double step = now - angle;
    step -= 2 * pi * std::round(step / (2 * pi));
    angle = now;
    if (turned + step >= 2 * pi)
      period = system.time() - settings.time_step * (turned + step - 2 * pi) / step;
    turned += step;
  }
  std::printf("DEM: period %.4f s, Jeffery %.4f s (St_r %.1e, %ld steps)\n", period, jeffery,
              shear * tau_r, system.step_count());
  EXPECT_NEAR(period / jeffery, 1, 0.01);
}

}  // namespace
}  // namespace shapeflow::coupling
