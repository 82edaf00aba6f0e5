// correlations/voidage/di_felice_1994 against Di Felice 1994's formula evaluated by hand and his
// own reading of it: beta = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2), smallest (3.05) at
// Re = 10^1.5; beta + 1 is the Richardson-Zaki exponent, 4.65 below Re = 0.2 (Richardson & Zaki
// 1954).
#include <gtest/gtest.h>

#include <cmath>

#include "correlations/voidage/di_felice_1994.hpp"

namespace shapeflow::correlations {
namespace {

TEST(DiFelice1994, ExponentFollowsTheFormula) {
  EXPECT_NEAR(di_felice_exponent(std::pow(10.0, 1.5)), 3.05, 1e-14);
  EXPECT_NEAR(di_felice_exponent(1.0), 3.488976, 1e-6);  // 3.7 - 0.65 e^-1.125
  EXPECT_NEAR(di_felice_exponent(1e-8), 3.7, 1e-12);
  EXPECT_NEAR(di_felice_exponent(1e8), 3.7, 1e-6);
  // Richardson-Zaki at low Re: n = beta + 1 within 2% of 4.65.
  EXPECT_NEAR(di_felice_exponent(0.01) + 1, 4.65, 0.02 * 4.65);
}

TEST(DiFelice1994, DragIsDallavalleTimesTheVoidageFunction) {
  const DiFelice1994 law;
  // (0.63 sqrt(100) + 4.8)^2 / 24 = 11.1^2 / 24.
  EXPECT_NEAR(law.isolated_drag(100), 5.13375, 1e-12);
  // At eps = 0.6, Re = 100: 5.13375 x 0.6^-(3.7 - 0.65 e^-0.125).
  EXPECT_NEAR(law.normalised_drag(0.6, 100), 25.35231061, 1e-7);
  EXPECT_NEAR(law.correction(0.6, 100), std::pow(0.6, -di_felice_exponent(100)), 1e-12);
}

}  // namespace
}  // namespace shapeflow::correlations
