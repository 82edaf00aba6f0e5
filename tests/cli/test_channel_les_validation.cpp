// The LES of the channel at Re_tau = 180 against the DNS of Moser, Kim & Mansour (1999), issue 7:
// studies/channel/les180.toml (48 x 64 x 48 cells, 40 h/u_tau, statistics over the last 25) on
// two ranks, about an hour. The mean velocity U+ within 3% of MKM's at every one of their points
// from y+ = 1 to the centre, and the peak of u'+ within 10% of theirs (2.66 at y+ = 15).
// Label validation (`make validate`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "tests/cli/run_command.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow {
namespace {

std::vector<std::vector<double>> table(const std::filesystem::path& file, char separator) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0])))
      continue;
    std::replace(line.begin(), line.end(), separator, ' ');
    std::stringstream s(line);
    std::vector<double> row;
    for (double v; s >> v;) row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t k = std::clamp<std::size_t>(std::size_t(it - x.begin()), 1, x.size() - 1);
  const double w = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return (1 - w) * y[k - 1] + w * y[k];
}

TEST(ChannelLesValidation, MeanProfileAndPeakRmsAgainstMoserKimMansour) {
  const std::filesystem::path source = SHAPEFLOW_SOURCE_DIR;
  const auto out = test::fresh_temp_dir("channel-les180") / "les180";
  const auto r = test::run_on(
      2, "channel " + (source / "studies/channel/les180.toml").string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Ours: both halves folded at equal y+ (the grid is symmetric).
  const auto ours = table(out / "profiles.csv", ',');
  const std::size_t n = ours.size();
  std::vector<double> y_plus, u_plus, u_rms;
  for (std::size_t j = 0; j < n / 2; ++j) {
    const auto &lower = ours[j], &upper = ours[n - 1 - j];
    y_plus.push_back(0.5 * (lower[1] + upper[1]));
    u_plus.push_back(0.5 * (lower[9] + upper[9]));
    u_rms.push_back(0.5 * (lower[10] + upper[10]));
  }
  const auto means = table(source / "studies/channel/reference/mkm-chan180/chan180.means", ' ');
  double worst = 0, where = 0;
  for (const auto& row : means) {
    if (row[1] < 1 || row[1] > y_plus.back()) continue;
    const double deviation = std::abs(interpolate(y_plus, u_plus, row[1]) / row[2] - 1);
    if (deviation > worst) {
      worst = deviation;
      where = row[1];
    }
  }
  const auto peak = std::max_element(u_rms.begin(), u_rms.end());
  const double peak_y = y_plus[std::size_t(peak - u_rms.begin())];
  std::printf(
      "U+ within %.2f%% of MKM (worst at y+ = %.1f); u'+ peak %.3f at y+ = %.1f (MKM 2.66 "
      "at 15: %+.1f%%)\n",
      100 * worst, where, *peak, peak_y, 100 * (*peak / 2.66 - 1));
  EXPECT_LT(worst, 0.03);
  EXPECT_NEAR(*peak, 2.66, 0.10 * 2.66);
}

}  // namespace
}  // namespace shapeflow
