#include "correlations/grid_extrapolation.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace shapeflow::correlations {

double richardson_extrapolate(double fine, double coarse, double refinement_ratio, double order) {
  return fine + (fine - coarse) / (std::pow(refinement_ratio, order) - 1);
}

double richardson_spread(double fine_std, double coarse_std, double refinement_ratio,
                         double order) {
  // f_0 = (1 + w) f_fine - w f_coarse, w = 1 / (r^p - 1).
  const double w = 1 / (std::pow(refinement_ratio, order) - 1);
  return std::hypot((1 + w) * fine_std, w * coarse_std);
}

namespace {

bool same_number(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
}

// One coefficient of one matched pair: extrapolated when it has an order, the fine value if not.
struct Tracker {
  std::string name;
  std::optional<double> order;
  LargestCorrection largest{};
  bool seen = false;

  void apply(double& value, double& spread, double coarse, double coarse_spread, double ratio,
             const std::string& point) {
    if (!order) return;
    const double fine = value;
    value = richardson_extrapolate(fine, coarse, ratio, *order);
    spread = richardson_spread(spread, coarse_spread, ratio, *order);
    if (!seen || std::abs(value - fine) > std::abs(largest.extrapolated - largest.fine))
      largest = {name, point, fine, coarse, value};
    seen = true;
  }
};

// The refinement ratio of a matched pair; an input error unless `fine` is the finer.
double refinement_ratio(double fine_cells, double coarse_cells, const std::string& point) {
  if (!(coarse_cells > 0) || !(fine_cells > coarse_cells))
    throw InputError(fmt::format(
        "point {}: d_eq/h is {:g} in the fine campaign and {:g} in the coarse one; the fine "
        "campaign must be the finer (the first results file is the fine one)",
        point, fine_cells, coarse_cells));
  return fine_cells / coarse_cells;
}

std::string joined(const std::string& fine, const std::string& coarse) {
  return fine == coarse ? fine : fine + "+" + coarse;
}

Provenance combined(const Provenance& fine, const Provenance& coarse) {
  return {fine.point, joined(fine.case_hash, coarse.case_hash),
          joined(fine.code_version, coarse.code_version)};
}

// Each fine row with its coarse twin, extrapolated by `extrapolate(row, twin, ratio)`; rows of
// either campaign without a twin are named in `unmatched`.
template <class Row, class Same, class Extrapolate>
std::vector<Row> pair_up(const std::vector<Row>& fine, const std::vector<Row>& coarse, Same same,
                         std::vector<std::string>& unmatched, Extrapolate extrapolate) {
  std::vector<Row> out;
  std::vector<bool> used(coarse.size(), false);
  for (const auto& f : fine) {
    std::size_t j = 0;
    while (j < coarse.size() && !same(f, coarse[j])) ++j;
    if (j == coarse.size()) {
      unmatched.push_back(f.provenance.point + " (fine)");
      continue;
    }
    used[j] = true;
    const Row& c = coarse[j];
    Row e = f;
    extrapolate(e, c, refinement_ratio(f.d_eq_over_h, c.d_eq_over_h, f.provenance.point));
    e.converged = f.converged && c.converged;
    e.provenance = combined(f.provenance, c.provenance);
    out.push_back(e);
  }
  for (std::size_t j = 0; j < coarse.size(); ++j)
    if (!used[j]) unmatched.push_back(coarse[j].provenance.point + " (coarse)");
  return out;
}

std::string orders_text(const ExtrapolationOrders& o) {
  std::string text;
  auto add = [&](const char* name, const std::optional<double>& p) {
    if (p) text += fmt::format("{}{} order {:g}", text.empty() ? "" : ", ", name, *p);
  };
  add("CD", o.cd);
  add("CL", o.cl);
  add("CT", o.ct);
  add("CR", o.cr);
  return text;
}

}  // namespace

ExtrapolatedResults extrapolate_results(const CampaignResults& fine, const CampaignResults& coarse,
                                        const ExtrapolationOrders& orders) {
  if (!orders.any())
    throw InputError("no coefficient to extrapolate: give an order to at least one");
  for (const auto& p : {orders.cd, orders.cl, orders.ct, orders.cr})
    if (p && !(*p > 0 && *p <= 8))
      throw InputError(fmt::format("an order of {:g}: expected one in (0, 8]", *p));
  if (fine.shape != coarse.shape || !same_number(fine.aspect_ratio, coarse.aspect_ratio))
    throw InputError(fmt::format(
        "the two campaigns are of different shapes ({} of aspect ratio {:g} and {} of {:g})",
        fine.shape, fine.aspect_ratio, coarse.shape, coarse.aspect_ratio));

  ExtrapolatedResults out;
  out.results = fine;
  out.results.translation.clear();
  out.results.rotation.clear();
  Tracker cd{"CD", orders.cd}, cl{"CL", orders.cl}, ct{"CT", orders.ct}, cr{"CR", orders.cr};

  auto same_translation = [](const TranslationResult& a, const TranslationResult& b) {
    return same_number(a.re, b.re) && same_number(a.phi_deg, b.phi_deg);
  };
  out.results.translation =
      pair_up(fine.translation, coarse.translation, same_translation, out.unmatched,
              [&](TranslationResult& e, const TranslationResult& c, double r) {
                cd.apply(e.cd, e.cd_std, c.cd, c.cd_std, r, e.provenance.point);
                cl.apply(e.cl, e.cl_std, c.cl, c.cl_std, r, e.provenance.point);
                ct.apply(e.ct, e.ct_std, c.ct, c.ct_std, r, e.provenance.point);
              });
  auto same_rotation = [](const RotationResult& a, const RotationResult& b) {
    return same_number(a.re_r, b.re_r) && a.axis == b.axis;
  };
  out.results.rotation = pair_up(fine.rotation, coarse.rotation, same_rotation, out.unmatched,
                                 [&](RotationResult& e, const RotationResult& c, double r) {
                                   cr.apply(e.cr, e.cr_std, c.cr, c.cr_std, r, e.provenance.point);
                                 });

  if (out.results.translation.empty() && out.results.rotation.empty())
    throw InputError(
        "no point of the fine campaign has a twin (same Re and phi, or Re_R and "
        "axis) in the coarse one");
  out.results.campaign = fmt::format("{} extrapolated with {} from {}", fine.campaign,
                                     orders_text(orders), coarse.campaign);
  out.results.code_version = joined(fine.code_version, coarse.code_version);
  for (const auto* t : {&cd, &cl, &ct, &cr})
    if (t->seen) out.largest.push_back(t->largest);
  return out;
}

}  // namespace shapeflow::correlations
