#pragma once
// Beetstra, van der Hoef & Kuipers 2007 (AIChE J. 53:489), fitted to lattice-Boltzmann
// simulations of random arrays of spheres (solids fraction phi = 1 - eps up to 0.6, Re_s to 1000):
//   F = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//     + 0.413 Re_s / (24 eps^2) (1/eps + 3 phi eps + 8.4 Re_s^-0.343)
//                               / (1 + 10^(3 phi) Re_s^(-(1 + 4 phi)/2)).
// Its low-Re part is the Carman-Kozeny law (10 phi / eps^2, Ergun's 150 being 8.33) plus the
// dilute limit; alone (phi = 0) it gives 1 + 0.413 Re_s / 24 (1 + 8.4 Re_s^-0.343) / (1 +
// Re_s^-1/2), up to 15% above Schiller-Naumann: the correction divides by it.
#include "correlations/voidage/voidage_law.hpp"

namespace shapeflow::correlations {

class Beetstra2007 final : public VoidageLaw {
 public:
  static constexpr std::string_view law_name = "beetstra2007";
  std::string_view name() const override { return law_name; }
  double normalised_drag(double voidage, double re) const override;
  double isolated_drag(double re) const override { return normalised_drag(1.0, re); }
};

}  // namespace shapeflow::correlations
