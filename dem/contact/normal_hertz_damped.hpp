#pragma once
#include <algorithm>
#include <cmath>

#include "dem/contact/normal_model.hpp"

namespace shapeflow::dem {

// Hertz with the viscous damping whose restitution is independent of the impact speed
// (Tsuji et al. 1992; Antypov & Elliott 2011, EPL 93:34006):
//   F = max(K delta^(3/2) + c delta^(1/4) d(delta)/dt, 0),   c = alpha(e) sqrt(m* K).
// In the variables x = delta / delta*, s = t v / delta* with delta* = (m v^2 / K)^(2/5) the impact
// obeys x'' = -max(x^(3/2) + alpha x^(1/4) x', 0), x(0) = 0, x'(0) = 1, whatever m, K and v, so the
// restitution -x'(end) is a function of alpha alone (Antypov & Elliott). alpha(e) is found once
// per restitution by solving that equation (RK4) inside a bisection, to 1e-7 in e.
class NormalHertzDamped final : public NormalModel {
 public:
  std::string name() const override { return "hertz_damped"; }
  void prepare(PairProperties& pair) const override;
  NormalCoefficients coefficients(const PairProperties& pair, double effective_radius,
                                  double effective_mass) const override;
  double contact_duration(const NormalCoefficients& c, double effective_mass, double restitution,
                          double speed) const override;

  struct Impact {
    double restitution;  // -x'(end)
    double duration;     // of the force pulse, in units of delta* / v
  };
  static Impact dimensionless_impact(double alpha);
  static double damping_for(double restitution);  // alpha(e)

  static constexpr bool uses_mass = true;
  // The repulsive force (>= 0) of one contact; pair.model_parameter = alpha(e), and
  // c delta^(1/4) = alpha sqrt(m* K_n) delta^(1/4) = alpha sqrt(4/3 E* m* sqrt(R* delta)).
  double force(const PairProperties& pair, const ContactState& s, ContactHistory&) const {
    const double damping =
        pair.model_parameter *
        std::sqrt(4.0 / 3.0 * pair.effective_youngs * s.effective_mass * s.root_radius_overlap);
    return std::max(hertz_force(pair.effective_youngs, s) + damping * s.overlap_rate, 0.0);
  }
};

}  // namespace shapeflow::dem
