#pragma once
#include <cmath>

#include "dem/contact/normal_model.hpp"

namespace shapeflow::dem {

// Hertzian loading with Walton-Braun hysteresis (paper eq 7, corrected). Loading:
// F = K_l delta^(3/2). Unloading from delta_max: F = K_u (delta - delta_0)^(3/2), with delta_0
// such that the branches meet at delta_max: delta_max - delta_0 = delta_max (K_l/K_u)^(2/3).
// The energy given back over the energy stored is (K_l/K_u)^(2/3) = e^2, so K_u = K_l / e^3 and
// delta_0 = delta_max (1 - e^2): the restitution is exact and independent of the impact speed.
// (The paper prints e = sqrt(K_u/K_l); for linear branches the relation is e = sqrt(K_l/K_u).)
// Reloading before separation follows the unloading branch back up to delta_max.
class NormalWaltonBraun final : public NormalModel {
 public:
  std::string name() const override { return "walton_braun"; }
  void prepare(PairProperties& pair) const override;
  NormalCoefficients coefficients(const PairProperties& pair, double effective_radius,
                                  double effective_mass) const override;
  double contact_duration(const NormalCoefficients& c, double effective_mass, double restitution,
                          double speed) const override;

  static constexpr bool uses_mass = false;
  // The repulsive force (>= 0) of one contact; pair.model_parameter = K_u / K_l.
  double force(const PairProperties& pair, const ContactState& s, ContactHistory& history) const {
    if (s.overlap >= history.max_overlap) {
      history.max_overlap = s.overlap;
      return hertz_force(pair.effective_youngs, s);
    }
    // delta_0 = delta_max (1 - (K_l/K_u)^(2/3)) = delta_max (1 - e^2).
    const double elastic =
        s.overlap - history.max_overlap * (1.0 - pair.restitution * pair.restitution);
    if (elastic <= 0) return 0.0;
    return pair.model_parameter * 4.0 / 3.0 * pair.effective_youngs * elastic *
           std::sqrt(s.effective_radius * elastic);
  }
};

}  // namespace shapeflow::dem
