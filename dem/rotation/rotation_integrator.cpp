#include "dem/rotation/rotation_integrator.hpp"

#include "core/input/did_you_mean.hpp"
#include "dem/rotation/seelen_2016.hpp"
#include "dem/rotation/zhao_van_wachem_2013.hpp"

namespace shapeflow::dem {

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
