#include "dem/contact/normal_hertz_damped.hpp"

#include <cmath>
#include <map>
#include <mutex>

namespace shapeflow::dem {

NormalHertzDamped::Impact NormalHertzDamped::dimensionless_impact(double alpha) {
  auto acceleration = [alpha](double x, double v) {
    if (x <= 0) return 0.0;
    return -std::max(x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v, 0.0);
  };
  double x = 0, v = 1, s = 0, pulse_end = -1;
  const double h = 2e-5;
  while (s < 100) {
    // The force pulse ends where the clamp first engages; the free flight to x = 0 follows.
    if (pulse_end < 0 && s > 0 && x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v <= 0)
      pulse_end = s;
    const double k1x = v, k1v = acceleration(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v);
    const double x_next = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_next = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x_next <= 0 && s > 0) {
      const double fraction = x / (x - x_next);  // separation inside the step
      return {-(v + fraction * (v_next - v)), pulse_end > 0 ? pulse_end : s + fraction * h};
    }
    x = x_next;
    v = v_next;
    s += h;
  }
  return {0.0, s};
}

double NormalHertzDamped::damping_for(double restitution) {
  static std::map<double, double> cache;
  static std::mutex guard;
  std::lock_guard lock(guard);
  if (auto it = cache.find(restitution); it != cache.end()) return it->second;
  if (restitution >= 1.0) return cache[restitution] = 0.0;
  double lo = 0, hi = 1;
  while (dimensionless_impact(hi).restitution > restitution) hi *= 2;
  while (hi - lo > 1e-9 * hi) {
    const double mid = 0.5 * (lo + hi);
    (dimensionless_impact(mid).restitution > restitution ? lo : hi) = mid;
  }
  return cache[restitution] = 0.5 * (lo + hi);
}

void NormalHertzDamped::prepare(PairProperties& pair) const {
  pair.model_parameter = damping_for(pair.restitution);
}

NormalCoefficients NormalHertzDamped::coefficients(const PairProperties& pair,
                                                   double effective_radius,
                                                   double effective_mass) const {
  NormalCoefficients c;
  c.stiffness = 4.0 / 3.0 * pair.effective_youngs * std::sqrt(effective_radius);
  c.damping = pair.model_parameter * std::sqrt(effective_mass * c.stiffness);
  return c;
}

double NormalHertzDamped::contact_duration(const NormalCoefficients& c, double mass,
                                           double restitution, double speed) const {
  const double delta_star = std::pow(mass * speed * speed / c.stiffness, 0.4);
  return dimensionless_impact(damping_for(restitution)).duration * delta_star / speed;
}

}  // namespace shapeflow::dem
