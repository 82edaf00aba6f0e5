#include "dem/rigid_impulse.hpp"

namespace shapeflow::dem {

namespace {
Vec3 world_inverse_inertia(const ParticleType& type, const Quat& q, const Vec3& torque) {
  if (type.is_sphere) return torque.cwiseProduct(type.inverse_inertia);
  return q * (q.conjugate() * torque).cwiseProduct(type.inverse_inertia).eval();
}
}  // namespace

double inverse_mass_along(const ParticleType& type, const Quat& q, const Vec3& arm, const Vec3& n) {
  return type.inverse_mass + world_inverse_inertia(type, q, arm.cross(n)).cross(arm).dot(n);
}

void apply_impulse(const ParticleType& type, const Quat& q, const Vec3& arm, const Vec3& impulse,
                   Vec3& velocity, Vec3& omega_body) {
  velocity += type.inverse_mass * impulse;
  const Vec3 spin = world_inverse_inertia(type, q, arm.cross(impulse));
  if (type.is_sphere)
    omega_body += spin;
  else
    omega_body += q.conjugate() * spin;
}

}  // namespace shapeflow::dem
