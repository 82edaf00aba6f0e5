#include "dem/contact/tangential_mindlin.hpp"

namespace shapeflow::dem {

Vec3 mindlin_tangential_force(double stiffness, double friction, const Vec3& normal,
                              const Vec3& tangential_velocity, double normal_force, double dt,
                              ContactHistory& history) {
  Vec3 force(history.tangential_force[0], history.tangential_force[1], history.tangential_force[2]);
  // Into the current contact plane, keeping the length.
  const double length = force.norm();
  force -= force.dot(normal) * normal;
  const double projected = force.norm();
  if (projected > 0) force *= length / projected;
  force -= stiffness * dt * tangential_velocity;
  const double cap = friction * normal_force;
  const double magnitude = force.norm();
  if (magnitude > cap) force *= cap / magnitude;  // gross sliding
  history.tangential_force[0] = force.x();
  history.tangential_force[1] = force.y();
  history.tangential_force[2] = force.z();
  return force;
}

}  // namespace shapeflow::dem
