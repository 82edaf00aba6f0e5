#pragma once
// Normal contact force laws, one class each, chosen by name. What depends on the materials alone
// (the Walton-Braun stiffness ratio, the damping constant alpha(e)) is derived once per pair by
// prepare(). The virtual interface serves set-up (the time-step check); the contact loop calls
// each law's inline force(pair, contact, history) through a loop compiled for that law
// (dem/contact/normal_laws.hpp), as LIGGGHTS compiles its granular models into its pair styles.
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

// One contact as the laws see it in the contact loop. sqrt(R* delta) is computed once, for the
// Hertz force 4/3 E* delta sqrt(R* delta) and the Mindlin stiffness 8 G* sqrt(R* delta).
struct ContactState {
  double overlap = 0;              // delta > 0
  double overlap_rate = 0;         // d(delta)/dt
  double effective_radius = 0;     // R*
  double effective_mass = 0;       // m* (only the laws with damping use it)
  double root_radius_overlap = 0;  // sqrt(R* delta)
};

// Hertz's elastic force K_n delta^(3/2) with K_n = 4/3 E* sqrt(R*) (paper eq 6).
inline double hertz_force(double effective_youngs, const ContactState& s) {
  return 4.0 / 3.0 * effective_youngs * s.overlap * s.root_radius_overlap;
}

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
  // The stiffness and damping of a contact of effective radius and mass (for the time-step check).
  virtual NormalCoefficients coefficients(const PairProperties& pair, double effective_radius,
                                          double effective_mass) const = 0;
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
