#include "dem/contact/tangential_mindlin.hpp"

#include <cmath>

namespace shapeflow::dem {

Vec3 mindlin_tangential_force(double stiffness, double friction, const Vec3& normal,
                              const Vec3& tangential_velocity, double normal_force, double dt,
                              ContactHistory& history) {
  Vec3 force(history.tangential_force[0], history.tangential_force[1], history.tangential_force[2]);
  // Into the current contact plane, keeping the length (squared norms: one root instead of two).
  const double length2 = force.squaredNorm();
  if (length2 > 0) {
    force -= force.dot(normal) * normal;
    const double projected2 = force.squaredNorm();
    if (projected2 > 0) force *= std::sqrt(length2 / projected2);
  }
  force -= stiffness * dt * tangential_velocity;
  const double cap = friction * normal_force;
  const double magnitude2 = force.squaredNorm();
  if (magnitude2 > cap * cap) force *= cap / std::sqrt(magnitude2);  // gross sliding
  history.tangential_force[0] = force.x();
  history.tangential_force[1] = force.y();
  history.tangential_force[2] = force.z();
  return force;
}

}  // namespace shapeflow::dem
