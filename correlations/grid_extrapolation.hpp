#pragma once
// A campaign run at two resolutions, extrapolated to zero cell size by Richardson (Celik et al.
// 2008, J. Fluids Eng. 130, 078001, eq. 4): f_0 = f_fine + (f_fine - f_coarse) / (r^p - 1), with
// r = (d_eq/h)_fine / (d_eq/h)_coarse. Two grids cannot measure the order p, so it is given per
// coefficient, from a three-grid study (studies/ibm/grid_convergence.py); a coefficient without
// an order keeps its fine-grid value.
#include <optional>
#include <string>
#include <vector>

#include "correlations/campaign_results.hpp"

namespace shapeflow::correlations {

struct ExtrapolationOrders {
  std::optional<double> cd, cl, ct, cr;
  bool any() const { return cd || cl || ct || cr; }
};

// Roache's f_0 from the fine and the coarse value.
double richardson_extrapolate(double fine, double coarse, double refinement_ratio, double order);
// The spread of f_0 from the two runs' own (independent) spreads.
double richardson_spread(double fine_std, double coarse_std, double refinement_ratio, double order);

// Where an extrapolation moved a coefficient furthest, for the report.
struct LargestCorrection {
  std::string coefficient, point;
  double fine = 0, coarse = 0, extrapolated = 0;
};

struct ExtrapolatedResults {
  CampaignResults results;                 // the matched points, extrapolated
  std::vector<std::string> unmatched;      // points of one campaign without a twin in the other
  std::vector<LargestCorrection> largest;  // one per extrapolated coefficient
};

// Points are matched by (Re, phi) or by (Re_R, axis). Throws InputError when the two campaigns
// are not of the same shape, when a matched pair is not finer in `fine` than in `coarse`, or when
// no point matches.
ExtrapolatedResults extrapolate_results(const CampaignResults& fine, const CampaignResults& coarse,
                                        const ExtrapolationOrders& orders);

}  // namespace shapeflow::correlations
