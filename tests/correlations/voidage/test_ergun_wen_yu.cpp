// correlations/voidage/ergun_wen_yu: below eps = 0.8 the per-particle drag of a fixed bed gives
// back Ergun's pressure drop exactly (-dp/dx eps = n F_d); above, Wen & Yu's eps^-3.65 times
// Schiller-Naumann.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "correlations/voidage/ergun_wen_yu.hpp"

namespace shapeflow::correlations {
namespace {

TEST(ErgunWenYu, FixedBedGivesErgunsPressureDrop) {
  const ErgunWenYu law;
  const double pi = std::numbers::pi;
  const double mu = 1.8e-5, rho = 1.2, d = 1e-3;
  for (double eps : {0.36, 0.45, 0.6, 0.75})
    for (double superficial : {0.01, 0.1, 1.0}) {
      const double phi = 1 - eps, re = rho * superficial * d / mu;
      const double drag = 3 * pi * mu * d * superficial * law.normalised_drag(eps, re);
      const double n = phi / (pi * d * d * d / 6);
      const double ergun = 150 * mu * phi * phi * superficial / (eps * eps * eps * d * d) +
                           1.75 * rho * phi * superficial * superficial / (eps * eps * eps * d);
      EXPECT_NEAR(n * drag / eps, ergun, 1e-12 * ergun) << eps << " " << superficial;
    }
}

TEST(ErgunWenYu, DiluteBranchIsWenYu) {
  const ErgunWenYu law;
  EXPECT_NEAR(law.normalised_drag(0.9, 10),
              (1 + 0.15 * std::pow(10.0, 0.687)) * std::pow(0.9, -3.65), 1e-12);
  EXPECT_NEAR(law.isolated_drag(2000), 0.44 * 2000 / 24, 1e-12);
}

}  // namespace
}  // namespace shapeflow::correlations
