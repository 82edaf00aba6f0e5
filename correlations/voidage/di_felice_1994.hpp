#pragma once
// Di Felice 1994 (Int. J. Multiphase Flow 20:153), the voidage function fitted to fluidization
// and sedimentation data: the single-particle drag at the superficial velocity times eps^-beta,
//   beta = 3.7 - 0.65 exp(-(1.5 - log10 Re_s)^2 / 2),
// with his single-sphere law C_D0 = (0.63 + 4.8 / sqrt(Re_s))^2 (Dallavalle), F = C_D0 Re_s / 24.
// beta + 1 is the Richardson-Zaki exponent n of hindered settling, U = U_t eps^n (4.7 at low Re,
// 3.05 + 1 at Re_s = 10^1.5).
#include "correlations/voidage/voidage_law.hpp"

namespace shapeflow::correlations {

double di_felice_exponent(double re);

class DiFelice1994 final : public VoidageLaw {
 public:
  static constexpr std::string_view law_name = "di-felice1994";
  std::string_view name() const override { return law_name; }
  double normalised_drag(double voidage, double re) const override;
  double isolated_drag(double re) const override;
};

}  // namespace shapeflow::correlations
