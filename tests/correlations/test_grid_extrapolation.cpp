// Richardson extrapolation of a campaign from two resolutions: exact for a coefficient whose error
// is c h^p with the given p (Celik et al. 2008, eq. 4), the fine value for a coefficient without an
// order, and refused when the campaigns do not pair up.
#include "correlations/grid_extrapolation.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

using namespace shapeflow;
using namespace shapeflow::correlations;

namespace {

// A coefficient with a grid error K (h/d)^p: what a run at d/h = n would measure.
double on_grid(double exact, double k, double order, double cells) {
  return exact + k * std::pow(1 / cells, order);
}

CampaignResults campaign(double cells, double order) {
  CampaignResults r{"spheroid", 2.5, 1.0, "ar2.5", "v1", {}, {}};
  for (double re : {10.0, 100.0})
    for (double phi : {0.0, 45.0}) {
      const std::string name = fmt::format("re{:g}_phi{:g}", re, phi);
      r.translation.push_back({re,
                               phi,
                               on_grid(1.2, 2.0, 2.0, cells),
                               on_grid(0.4, -1.5, order, cells),
                               on_grid(0.46, 1.9, order, cells),
                               0.001,
                               0.002,
                               0.003,
                               true,
                               cells,
                               {name, "hash", "v1"}});
    }
  r.rotation.push_back({10.0,
                        RotationAxis::axial,
                        on_grid(0.8, 0.9, order, cells),
                        0.004,
                        true,
                        cells,
                        {"rotation_re10_axial", "hash", "v1"}});
  return r;
}

}  // namespace

TEST(GridExtrapolation, IsExactForAnErrorOfTheGivenOrder) {
  // d/h 12 and 16, the spheroid campaigns' pair (studies/correlations/README.md).
  for (double order : {0.72, 1.0, 2.0}) {
    const double r = 16.0 / 12.0;
    EXPECT_NEAR(richardson_extrapolate(on_grid(0.46, 1.9, order, 16), on_grid(0.46, 1.9, order, 12),
                                       r, order),
                0.46, 1e-13)
        << order;
  }
}

TEST(GridExtrapolation, SpreadFollowsTheWeightsOfTheTwoRuns) {
  // f_0 = (1 + w) f_16 - w f_12 with w = 1 / (4/3 - 1) = 3 at first order.
  EXPECT_NEAR(richardson_spread(0.01, 0, 16.0 / 12.0, 1), 0.04, 1e-14);
  EXPECT_NEAR(richardson_spread(0, 0.01, 16.0 / 12.0, 1), 0.03, 1e-14);
  EXPECT_NEAR(richardson_spread(0.01, 0.01, 16.0 / 12.0, 1), 0.05, 1e-14);
}

TEST(GridExtrapolation, ExtrapolatesTheNamedCoefficientsAndKeepsTheOthers) {
  const auto fine = campaign(16, 1), coarse = campaign(12, 1);
  ExtrapolationOrders orders;
  orders.cl = 1;
  orders.ct = 1;
  orders.cr = 1;
  const auto e = extrapolate_results(fine, coarse, orders);
  ASSERT_EQ(e.results.translation.size(), 4u);
  ASSERT_EQ(e.results.rotation.size(), 1u);
  EXPECT_TRUE(e.unmatched.empty());
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& p = e.results.translation[i];
    EXPECT_EQ(p.cd, fine.translation[i].cd);  // no order: the fine value, untouched
    EXPECT_EQ(p.cd_std, fine.translation[i].cd_std);
    EXPECT_NEAR(p.cl, 0.4, 1e-13);
    EXPECT_NEAR(p.ct, 0.46, 1e-13);
    EXPECT_NEAR(p.ct_std, std::hypot(4 * 0.003, 3 * 0.003), 1e-14);
    EXPECT_EQ(p.d_eq_over_h, 16);
    EXPECT_EQ(p.provenance.point, fine.translation[i].provenance.point);
  }
  EXPECT_NEAR(e.results.rotation[0].cr, 0.8, 1e-13);
  EXPECT_NE(e.results.campaign.find("CL order 1, CT order 1, CR order 1"), std::string::npos)
      << e.results.campaign;
  ASSERT_EQ(e.largest.size(), 3u);
  EXPECT_EQ(e.largest[1].coefficient, "CT");
  EXPECT_NEAR(e.largest[1].extrapolated, 0.46, 1e-13);
}

TEST(GridExtrapolation, AWrongOrderLeavesTheErrorItDoesNotModel) {
  // A second-order error extrapolated as if first order overshoots: by (r^2 - 1) / (r - 1) - 1 =
  // r = 4/3 of the fine grid's error, beyond the exact value.
  const auto fine = campaign(16, 2), coarse = campaign(12, 2);
  ExtrapolationOrders orders;
  orders.ct = 1;
  const auto e = extrapolate_results(fine, coarse, orders);
  const double fine_error = 1.9 / 256;
  EXPECT_NEAR(e.results.translation[0].ct, 0.46 - 4.0 / 3.0 * fine_error, 1e-13);
}

TEST(GridExtrapolation, PointsWithoutATwinAreLeftOutAndNamed) {
  auto fine = campaign(16, 1), coarse = campaign(12, 1);
  coarse.translation.pop_back();
  coarse.rotation[0].axis = RotationAxis::transverse;
  ExtrapolationOrders orders;
  orders.ct = 1;
  const auto e = extrapolate_results(fine, coarse, orders);
  EXPECT_EQ(e.results.translation.size(), 3u);
  EXPECT_TRUE(e.results.rotation.empty());
  ASSERT_EQ(e.unmatched.size(), 3u);
  EXPECT_EQ(e.unmatched[0], "re100_phi45 (fine)");
  EXPECT_EQ(e.unmatched[1], "rotation_re10_axial (fine)");
  EXPECT_EQ(e.unmatched[2], "rotation_re10_axial (coarse)");
}

TEST(GridExtrapolation, RefusesCampaignsThatDoNotPairUp) {
  ExtrapolationOrders orders;
  orders.ct = 1;
  // Swapped: the first must be the finer.
  EXPECT_THROW(extrapolate_results(campaign(12, 1), campaign(16, 1), orders), InputError);
  EXPECT_THROW(extrapolate_results(campaign(16, 1), campaign(16, 1), orders), InputError);
  auto other_shape = campaign(12, 1);
  other_shape.aspect_ratio = 1.25;
  EXPECT_THROW(extrapolate_results(campaign(16, 1), other_shape, orders), InputError);
  auto elsewhere = campaign(12, 1);
  for (auto& p : elsewhere.translation) p.re *= 3;
  elsewhere.rotation.clear();
  EXPECT_THROW(extrapolate_results(campaign(16, 1), elsewhere, orders), InputError);
  EXPECT_THROW(extrapolate_results(campaign(16, 1), campaign(12, 1), ExtrapolationOrders{}),
               InputError);
  orders.ct = 0;
  EXPECT_THROW(extrapolate_results(campaign(16, 1), campaign(12, 1), orders), InputError);
}
