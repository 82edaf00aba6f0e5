#pragma once
// Ergun 1952 below eps = 0.8 and Wen & Yu 1966 above, as Gidaspow 1994 joins them (the law of van
// Wachem et al. 2001's fluidized-bed simulations):
//   eps < 0.8:  F = (150 phi + 1.75 Re_s) / (18 eps^2)   (Ergun's pressure drop, per particle),
//   eps >= 0.8: F = C_D(Re_s) Re_s / 24 eps^-3.65,  C_D = 24/Re_s (1 + 0.15 Re_s^0.687), 0.44 above
//               Re_s = 1000.
// The two branches do not meet at 0.8 (Gidaspow's switch is a jump of up to a factor 2 or so).
#include "correlations/voidage/voidage_law.hpp"

namespace shapeflow::correlations {

class ErgunWenYu final : public VoidageLaw {
 public:
  static constexpr std::string_view law_name = "ergun-wen-yu";
  std::string_view name() const override { return law_name; }
  double normalised_drag(double voidage, double re) const override;
  double isolated_drag(double re) const override;
};

}  // namespace shapeflow::correlations
