#include "dem/hard_wall.hpp"

namespace shapeflow::dem {

bool rebound_from(const Wall& wall, const ParticleType& type, double restitution, RigidState s) {
  const Vec3& n = wall.normal;
  // The deepest sub-sphere.
  double overlap = 0;
  Vec3 arm = Vec3::Zero();
  for (const auto& sphere : type.spheres) {
    const Vec3 offset = s.orientation * sphere.centre;
    const double depth = sphere.radius - wall.distance(s.position + offset);
    if (depth > overlap) {
      overlap = depth;
      arm = offset - sphere.radius * n;
    }
  }
  if (overlap <= 0) return false;
  s.position += overlap * n;
  auto world_inverse_inertia = [&](const Vec3& torque) -> Vec3 {
    if (type.is_sphere) return torque.cwiseProduct(type.inverse_inertia);
    return s.orientation *
           (s.orientation.conjugate() * torque).cwiseProduct(type.inverse_inertia).eval();
  };
  const Vec3 omega = type.is_sphere ? s.omega_body : Vec3(s.orientation * s.omega_body);
  const double approach = (s.velocity + omega.cross(arm) - wall.velocity).dot(n);
  if (approach >= 0) return true;  // moved out, already leaving
  const double reduced = type.inverse_mass + world_inverse_inertia(arm.cross(n)).cross(arm).dot(n);
  const double impulse = -(1 + restitution) * approach / reduced;
  s.velocity += impulse * type.inverse_mass * n;
  const Vec3 spin = world_inverse_inertia(arm.cross(impulse * n));
  if (type.is_sphere)
    s.omega_body += spin;
  else
    s.omega_body += s.orientation.conjugate() * spin;
  return true;
}

}  // namespace shapeflow::dem
