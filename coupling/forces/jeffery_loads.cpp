#include "coupling/forces/jeffery_loads.hpp"

#include <cmath>

#include "core/error.hpp"

namespace shapeflow::coupling {

namespace {
// Gallily & Cohen's integrals alpha0 (= beta0) and gamma0 of a spheroid of aspect ratio l; near
// a sphere (|l - 1| < 1e-4) their common limit 2/3 (the closed forms lose digits there).
void shape_integrals(double l, double& alpha0, double& gamma0) {
  if (std::abs(l - 1) < 1e-4) {
    alpha0 = gamma0 = 2.0 / 3.0;
    return;
  }
  const double l2 = l * l;
  if (l > 1) {  // prolate
    const double s = std::sqrt(l2 - 1);
    const double log_term = std::log((l - s) / (l + s));
    alpha0 = l2 / (l2 - 1) + l / (2 * s * s * s) * log_term;
    gamma0 = -2 / (l2 - 1) - l / (s * s * s) * log_term;
  } else {  // oblate
    const double s = std::sqrt(1 - l2);
    const double angle = std::atan(s / l);
    alpha0 = -l2 / (1 - l2) + l / (s * s * s) * angle;  // the same integrals for l < 1
    gamma0 = 2 / (1 - l2) - 2 * l / (s * s * s) * angle;
  }
}
}  // namespace

JefferyResistance jeffery_resistance(double d_eq, double l, double mu) {
  if (!(l > 0) || !(d_eq > 0) || !(mu > 0))
    throw InputError("Jeffery's torque needs a positive aspect ratio, diameter and viscosity");
  const double a = 0.5 * d_eq / std::cbrt(l);  // equatorial semi-axis: a^2 c = (d_eq / 2)^3
  double alpha0, gamma0;
  shape_integrals(l, alpha0, gamma0);
  JefferyResistance k;
  k.transverse = 16 * pi * mu * a * a * a * l * (1 + l * l) / (3 * (alpha0 + l * l * gamma0));
  k.axial = 32 * pi * mu * a * a * a * l / (3 * (alpha0 + alpha0));
  k.beta = (l * l - 1) / (l * l + 1);
  return k;
}

JefferyLoads::JefferyLoads(std::shared_ptr<const HydrodynamicModel> forces, double d_eq,
                           double aspect_ratio, double viscosity)
    : forces_(std::move(forces)), k_(jeffery_resistance(d_eq, aspect_ratio, viscosity)) {}

Vec3 JefferyLoads::torque(const FluidAtParticle& fluid, const ParticleMotion& particle) const {
  const Mat3 to_world = particle.orientation.toRotationMatrix();
  const Mat3 to_body = to_world.transpose();
  const Mat3& g = fluid.velocity_gradient;
  const Mat3 strain = to_body * (0.5 * (g + g.transpose())) * to_world;  // body frame
  const Vec3 half_vorticity(0.5 * (g(2, 1) - g(1, 2)), 0.5 * (g(0, 2) - g(2, 0)),
                            0.5 * (g(1, 0) - g(0, 1)));
  const Vec3 omega_f = to_body * half_vorticity, omega_p = to_body * particle.angular_velocity;
  const Vec3 body(k_.transverse * (omega_f.x() - k_.beta * strain(1, 2) - omega_p.x()),
                  k_.transverse * (omega_f.y() + k_.beta * strain(0, 2) - omega_p.y()),
                  k_.axial * (omega_f.z() - omega_p.z()));
  return to_world * body;
}

HydrodynamicLoads JefferyLoads::loads(const FluidAtParticle& fluid, const ParticleMotion& particle,
                                      correlations::RangeCounters& counters) const {
  HydrodynamicLoads out;
  if (forces_) out = forces_->loads(fluid, particle, counters);
  out.pitching = Vec3::Zero();
  out.rotational = torque(fluid, particle);
  return out;
}

}  // namespace shapeflow::coupling
