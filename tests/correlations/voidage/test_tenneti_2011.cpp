// correlations/voidage/tenneti_2011 against the published formula (Tenneti, Garg & Subramaniam
// 2011, eqs 18 to 21) evaluated independently (Python), times eps for the drag without the mean
// pressure gradient's share; alone it is Schiller-Naumann.
#include <gtest/gtest.h>

#include <cmath>

#include "correlations/voidage/tenneti_2011.hpp"

namespace shapeflow::correlations {
namespace {

TEST(Tenneti2011, MatchesThePublishedFormula) {
  const Tenneti2011 law;
  EXPECT_NEAR(law.normalised_drag(0.7, 100), 15.63641344, 1e-7);
  // phi = 0.4, Re -> 0: 0.6 (1/0.216 + 5.81 0.4/0.216 + 0.48 0.4^(1/3)/0.1296).
  EXPECT_NEAR(law.normalised_drag(0.6, 0.0), 10.8706, 1e-4);
  EXPECT_NEAR(law.isolated_drag(100), 1 + 0.15 * std::pow(100.0, 0.687), 1e-12);
}

}  // namespace
}  // namespace shapeflow::correlations
