#include "dem/hard_wall.hpp"

#include "dem/rigid_impulse.hpp"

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
  const Vec3 omega = type.is_sphere ? s.omega_body : Vec3(s.orientation * s.omega_body);
  const double approach = (s.velocity + omega.cross(arm) - wall.velocity).dot(n);
  if (approach >= 0) return true;  // moved out, already leaving
  const double impulse =
      restitution_impulse(approach, restitution, inverse_mass_along(type, s.orientation, arm, n));
  apply_impulse(type, s.orientation, arm, impulse * n, s.velocity, s.omega_body);
  return true;
}

}  // namespace shapeflow::dem
