#include "dem/contact/normal_walton_braun.hpp"

#include <cmath>

namespace shapeflow::dem {

// K_u / K_l = 1 / e^3.
void NormalWaltonBraun::prepare(PairProperties& pair) const {
  pair.model_parameter = 1.0 / std::pow(pair.restitution, 3);
}

NormalCoefficients NormalWaltonBraun::coefficients(const PairProperties& pair,
                                                   double effective_radius, double) const {
  NormalCoefficients c;
  c.stiffness = 4.0 / 3.0 * pair.effective_youngs * std::sqrt(effective_radius);
  c.unloading_stiffness = c.stiffness * pair.model_parameter;
  c.plastic_fraction = 1.0 - pair.restitution * pair.restitution;
  return c;
}

// Half a Hertz impact on the loading branch at the impact speed v, half on the unloading branch
// (stiffness K_u) at the rebound speed e v.
double NormalWaltonBraun::contact_duration(const NormalCoefficients& c, double mass,
                                           double restitution, double speed) const {
  return 0.5 * (hertz_duration(c.stiffness, mass, speed) +
                hertz_duration(c.unloading_stiffness, mass, restitution * speed));
}

}  // namespace shapeflow::dem
