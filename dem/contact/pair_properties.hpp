#pragma once
// Material properties per particle type (and per wall), and the derived properties of a pair,
// computed once at set-up with a mixing rule per pair (as LAMMPS' mix_coeffs), never in the
// contact loop.
#include <string>

namespace shapeflow::dem {

struct Material {
  double youngs_modulus = 0;  // Pa
  double poisson_ratio = 0;
  double restitution = 1;  // coefficient of normal restitution
  double friction = 0;     // Coulomb coefficient
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

// Throws InputError naming `context` if a value is out of its physical range.
void validate(const Material& m, const std::string& context);

struct PairProperties {
  double effective_youngs = 0;  // E*: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2
  double effective_shear = 0;   // G*: 1/G* = (2 - nu1)/G1 + (2 - nu2)/G2
  double restitution = 1;
  double friction = 0;
  double model_parameter = 0;  // set once by the normal model (NormalModel::prepare)
};

// A pair of materials. Restitution and friction: the smaller of the two, the choice that never
// makes a pair more elastic or more slippery than its weaker partner.
PairProperties mix(const Material& a, const Material& b);

// R* = R1 R2 / (R1 + R2); a wall is a sphere of infinite radius (R* = R).
inline double effective(double a, double b) {
  return a * b / (a + b);
}

}  // namespace shapeflow::dem
