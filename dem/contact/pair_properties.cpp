#include "dem/contact/pair_properties.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.hpp"

namespace shapeflow::dem {

void validate(const Material& m, const std::string& context) {
  auto fail = [&](const std::string& what) { throw InputError(context + ": " + what); };
  if (!(m.youngs_modulus > 0))
    fail(fmt::format("Young's modulus must be > 0, got {}", m.youngs_modulus));
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    fail(fmt::format("Poisson's ratio must lie in (-1, 0.5), got {}", m.poisson_ratio));
  if (!(m.restitution > 0 && m.restitution <= 1))
    fail(fmt::format("restitution must lie in (0, 1], got {}", m.restitution));
  if (!(m.friction >= 0)) fail(fmt::format("friction must be >= 0, got {}", m.friction));
}

PairProperties mix(const Material& a, const Material& b) {
  PairProperties p;
  p.effective_youngs = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                              (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  // Mindlin's effective shear modulus (references: the paper's G* definition corrected).
  p.effective_shear =
      1.0 / ((2 - a.poisson_ratio) / a.shear_modulus() + (2 - b.poisson_ratio) / b.shear_modulus());
  p.restitution = std::min(a.restitution, b.restitution);
  p.friction = std::min(a.friction, b.friction);
  return p;
}

}  // namespace shapeflow::dem
