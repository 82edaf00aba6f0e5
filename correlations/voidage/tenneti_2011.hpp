#pragma once
// Tenneti, Garg & Subramaniam 2011 (Int. J. Multiphase Flow 37:1072), fitted to particle-resolved
// simulations of fixed random arrays (phi 0.1 to 0.5, Re_s 0.01 to 300):
//   F_T = F_isol / eps^3 + F_phi + F_phi,Re,   F_isol = 1 + 0.15 Re_s^0.687 (Schiller-Naumann),
//   F_phi = 5.81 phi / eps^3 + 0.48 phi^(1/3) / eps^4,   F_phi,Re = phi^3 Re_s (0.95 + 0.61 phi^3 /
//   eps^2).
// Their F_T is the whole fluid force, the mean pressure gradient's share included; the drag alone
// is eps F_T (a fixed bed: -grad p = n F_total, -grad p eps = n F_d), which is what this returns:
// at phi = 0.4 and Re -> 0, 10.9 against Beetstra's 11.8.
#include "correlations/voidage/voidage_law.hpp"

namespace shapeflow::correlations {

class Tenneti2011 final : public VoidageLaw {
 public:
  static constexpr std::string_view law_name = "tenneti2011";
  std::string_view name() const override { return law_name; }
  double normalised_drag(double voidage, double re) const override;
  double isolated_drag(double re) const override { return normalised_drag(1.0, re); }
};

}  // namespace shapeflow::correlations
