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
  std::vector<Quat> orientation;  // body to world
  std::vector<Vec3> omega_body;   // as the rotation integrator stores it
  std::vector<Vec3> force;        // world frame, this step
  std::vector<Vec3> torque;       // world frame, about the centre of mass (paper eq 9)
  // Filled by the coupling (fluid forces and torques, world frame). Empty until
  // enable_external_loads(): a standalone DEM run then streams no arrays of zeros.
  std::vector<Vec3> external_force;
  std::vector<Vec3> external_torque;

  std::size_t size() const { return id.size(); }
  // Applies f to every per-particle array (those of the external loads when enabled), for
  // operations that treat all fields alike: reordering, truncating, appending.
  template <class F>
  void for_each_field(F&& f) {
    f(id);
    f(type);
    f(position);
    f(velocity);
    f(orientation);
    f(omega_body);
    f(force);
    f(torque);
    if (external_loads_) {
      f(external_force);
      f(external_torque);
    }
  }
  void resize(std::size_t n) {
    for_each_field([n](auto& field) { field.resize(n); });
  }
  bool has_external_loads() const { return external_loads_; }
  void enable_external_loads() {
    external_loads_ = true;
    external_force.resize(size(), Vec3::Zero());
    external_torque.resize(size(), Vec3::Zero());
  }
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
    if (external_loads_) {
      external_force.push_back(Vec3::Zero());
      external_torque.push_back(Vec3::Zero());
    }
  }

 private:
  bool external_loads_ = false;
};

}  // namespace shapeflow::dem
