#include "coupling/forces/correlation_loads.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "ibm/coefficients.hpp"

namespace shapeflow::coupling {

CorrelationLoads::CorrelationLoads(std::shared_ptr<const correlations::Correlation> correlation,
                                   PointParticleShape shape, FluidProperties fluid,
                                   bool rotational_torque,
                                   std::shared_ptr<const correlations::VoidageLaw> voidage_law)
    : correlation_(std::move(correlation)),
      guard_(*correlation_),
      shape_(shape),
      fluid_(fluid),
      rotational_torque_(rotational_torque),
      voidage_law_(std::move(voidage_law)) {
  if (rotational_torque_ && !correlation_->has_rotation())
    throw InputError("the correlation " + correlation_->name() +
                     " has no rotational torque coefficient C_R: give one with rotation, or "
                     "switch the rotational torque off");
  if (!(shape_.d_eq > 0) || !(fluid_.density > 0) || !(fluid_.viscosity > 0))
    throw InputError("hydrodynamic loads need a positive diameter, fluid density and viscosity");
}

HydrodynamicLoads CorrelationLoads::loads(const FluidAtParticle& fluid,
                                          const ParticleMotion& particle,
                                          correlations::RangeCounters& counters) const {
  const double rho = fluid_.density, mu = fluid_.viscosity, d = shape_.d_eq;
  HydrodynamicLoads out;
  out.pressure = -shape_.volume() * fluid.pressure_gradient;  // eq 2 (sign: see the header)
  const Vec3 axis = particle.orientation * shape_.body_axis;

  const double eps = fluid.voidage;
  if (!(eps > 0 && eps <= 1))
    throw Error(
        fmt::format("hydrodynamic loads: a voidage of {} at the particle (expected (0, 1])", eps));
  const Vec3 u = fluid.velocity - particle.velocity;
  const double speed = u.norm();
  if (speed > 0) {
    const ibm::FlowFrame frame = ibm::flow_frame(u, axis);
    out.re = rho * speed * d / mu;
    out.phi = correlations::fold_angle(
        std::acos(std::clamp(frame.stream.dot(axis.normalized()), -1.0, 1.0)));
    const correlations::Coefficients c = guard_.at(out.re, out.phi, counters);
    const double q = 0.5 * rho * speed * speed;
    out.drag = c.cd * q * (pi * d * d / 4) * frame.stream;  // eq 10
    if (voidage_law_ && eps < 1) {  // the suspension's drag at the superficial slip
      const double re_s = eps * out.re;
      const double cd_s = guard_.at(re_s, out.phi, counters).cd;
      out.drag = voidage_law_->correction(eps, re_s) * cd_s * (eps * eps * q) * (pi * d * d / 4) *
                 frame.stream;
    }
    out.lift = c.cl * q * (pi * d * d / 4) * frame.lift;            // eq 11
    out.pitching = c.ct * q * (pi * d * d * d / 8) * frame.normal;  // eq 12
  }

  const Vec3 omega = 0.5 * fluid.vorticity - particle.angular_velocity;  // eq 14
  const double spin = omega.norm();
  if (rotational_torque_ && spin > 0) {
    out.re_r = rho * spin * d * d / mu;
    const Vec3 a = axis.normalized();
    const Vec3 axial = omega.dot(a) * a, transverse = omega - axial;
    const double scale = 0.5 * rho * std::pow(d / 2, 5) * spin;  // eq 13, exponent 5
    out.rotational =
        scale *
        (guard_.rotation(out.re_r, correlations::RotationAxis::axial, counters) * axial +
         guard_.rotation(out.re_r, correlations::RotationAxis::transverse, counters) * transverse);
  }
  return out;
}

}  // namespace shapeflow::coupling
