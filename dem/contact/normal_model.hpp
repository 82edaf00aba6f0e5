#pragma once
// Normal contact force laws, one class each, chosen by name. What depends on the materials alone
// (the Walton-Braun stiffness ratio, the damping constant alpha(e)) is derived once per pair by
// prepare(); coefficients() then only scales it by the contact's radius and mass.
#include <memory>
#include <string>
#include <vector>

#include "dem/contact/pair_properties.hpp"

namespace shapeflow::dem {

// What one contact remembers between steps.
struct ContactHistory {
  double tangential_force[3] = {0, 0, 0};
  double max_overlap = 0;
};

struct NormalCoefficients {
  double stiffness = 0;            // K_n = 4/3 E* sqrt(R*) (paper eq 6, loading)
  double unloading_stiffness = 0;  // Walton-Braun
  double damping = 0;              // damped Hertz: c in c delta^(1/4) d(delta)/dt
  double plastic_fraction = 0;     // Walton-Braun: delta_0 / delta_max = 1 - e^2
};

class NormalModel {
 public:
  virtual ~NormalModel() = default;
  virtual std::string name() const = 0;
  // Stores in pair.model_parameter what the model derives from the restitution, once per pair.
  virtual void prepare(PairProperties& pair) const = 0;
  // Cheap: called per contact with the contact's effective radius and mass.
  virtual NormalCoefficients coefficients(const PairProperties& pair, double effective_radius,
                                          double effective_mass) const = 0;
  // The repulsive force magnitude (>= 0) at overlap delta > 0 growing at rate delta_dot.
  virtual double force(const NormalCoefficients& c, double overlap, double overlap_rate,
                       ContactHistory& history) const = 0;
  // Duration of a normal impact at `speed` (for the time-step check).
  virtual double contact_duration(const NormalCoefficients& c, double effective_mass,
                                  double restitution, double speed) const = 0;
};

using NormalModelPtr = std::unique_ptr<NormalModel>;

std::vector<std::string> normal_model_names();
NormalModelPtr make_normal_model(const std::string& name);

// Hertz's elastic impact (F = K delta^(3/2)) of effective mass m at speed v:
// delta_max = (5 m v^2 / (4 K))^(2/5), F_max = K delta_max^(3/2),
// t_c = 2 delta_max / v * integral_0^1 (1 - x^(5/2))^(-1/2) dx = (4/5) B(2/5, 1/2) delta_max / v.
double hertz_max_overlap(double stiffness, double mass, double speed);
double hertz_duration(double stiffness, double mass, double speed);

}  // namespace shapeflow::dem
