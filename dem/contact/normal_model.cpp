#include "dem/contact/normal_model.hpp"

#include <cmath>

#include "core/input/did_you_mean.hpp"
#include "dem/contact/normal_hertz_damped.hpp"
#include "dem/contact/normal_walton_braun.hpp"

namespace shapeflow::dem {

double hertz_max_overlap(double stiffness, double mass, double speed) {
  return std::pow(1.25 * mass * speed * speed / stiffness, 0.4);
}

double hertz_duration(double stiffness, double mass, double speed) {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);  // B(2/5, 1/2)
  return 0.8 * beta * hertz_max_overlap(stiffness, mass, speed) / speed;
}

std::vector<std::string> normal_model_names() {
  return {"walton_braun", "hertz_damped"};
}

NormalModelPtr make_normal_model(const std::string& name) {
  if (name == "walton_braun") return std::make_unique<NormalWaltonBraun>();
  if (name == "hertz_damped") return std::make_unique<NormalHertzDamped>();
  throw_unknown_name("normal contact model", name, normal_model_names());
}

}  // namespace shapeflow::dem
