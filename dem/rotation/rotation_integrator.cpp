#include "dem/rotation/rotation_integrator.hpp"

#include <cmath>

#include "core/input/did_you_mean.hpp"
#include "dem/rotation/seelen_2016.hpp"
#include "dem/rotation/zhao_van_wachem_2013.hpp"

namespace shapeflow::dem {

Quat rotation_quaternion(const Vec3& omega, double h) {
  const double magnitude = omega.norm();
  if (magnitude == 0.0) return Quat::Identity();
  const double angle = magnitude * h;
  const Vec3 axis = std::sin(angle) / magnitude * omega;
  return Quat(std::cos(angle), axis.x(), axis.y(), axis.z());
}

Vec3 RotationIntegrator::initial_omega(const RotationState& s, const Vec3&, const Vec3&,
                                       double) const {
  return s.omega_body;
}

Vec3 RotationIntegrator::omega_now(const RotationState& s, const Vec3&, const Vec3&, double) const {
  return s.omega_body;
}

std::vector<std::string> rotation_integrator_names() {
  return {"zhao_van_wachem_2013", "seelen_2016"};
}

RotationIntegratorPtr make_rotation_integrator(const std::string& name) {
  if (name == "zhao_van_wachem_2013") return std::make_unique<ZhaoVanWachem2013>();
  if (name == "seelen_2016") return std::make_unique<Seelen2016>();
  throw_unknown_name("rotation integrator", name, rotation_integrator_names());
}

}  // namespace shapeflow::dem
