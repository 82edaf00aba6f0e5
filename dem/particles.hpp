#pragma once
// Particle storage, one array per field (structure of arrays), so the contact and integration
// loops stream through what they use.
#include <cstdint>
#include <vector>

#include "core/math.hpp"

namespace shapeflow::dem {

struct Particles {
  std::vector<std::int64_t> id;
  std::vector<int> type;
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Quat> orientation;     // body to world
  std::vector<Vec3> omega_body;      // as the rotation integrator stores it
  std::vector<Vec3> force;           // world frame, this step
  std::vector<Vec3> torque;          // world frame, about the centre of mass (paper eq 9)
  std::vector<Vec3> external_force;  // filled by the coupling (fluid forces)
  std::vector<Vec3> external_torque;

  std::size_t size() const { return id.size(); }
  void add(std::int64_t particle_id, int particle_type, const Vec3& x, const Vec3& v,
           const Quat& q = Quat::Identity(), const Vec3& omega = Vec3::Zero()) {
    id.push_back(particle_id);
    type.push_back(particle_type);
    position.push_back(x);
    velocity.push_back(v);
    orientation.push_back(q);
    omega_body.push_back(omega);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    external_force.push_back(Vec3::Zero());
    external_torque.push_back(Vec3::Zero());
  }
};

}  // namespace shapeflow::dem
