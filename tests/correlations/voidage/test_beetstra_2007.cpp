// correlations/voidage/beetstra_2007 against the published formula (Beetstra, van der Hoef &
// Kuipers 2007, eq 22) evaluated independently (Python, 10 digits) and its limits: Carman-Kozeny
// plus the dilute term at Re -> 0, Stokes' drag for a particle alone in Stokes flow.
#include <gtest/gtest.h>

#include <cmath>

#include "correlations/voidage/beetstra_2007.hpp"

namespace shapeflow::correlations {
namespace {

TEST(Beetstra2007, MatchesThePublishedFormula) {
  const Beetstra2007 law;
  EXPECT_NEAR(law.normalised_drag(0.8, 50), 8.91584938, 1e-7);
  EXPECT_NEAR(law.normalised_drag(0.5, 200), 76.5340737, 1e-6);
  EXPECT_NEAR(law.isolated_drag(100), 5.272248975, 1e-8);
}

TEST(Beetstra2007, StokesLimits) {
  const Beetstra2007 law;
  EXPECT_DOUBLE_EQ(law.normalised_drag(1.0, 0.0), 1.0);  // Stokes' drag alone
  // 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi)) at phi = 0.4.
  EXPECT_NEAR(law.normalised_drag(0.6, 0.0), 11.111111 + 0.36 * (1 + 1.5 * std::sqrt(0.4)), 1e-6);
  EXPECT_NEAR(law.normalised_drag(0.6, 1e-10), law.normalised_drag(0.6, 0.0), 1e-6);
}

}  // namespace
}  // namespace shapeflow::correlations
