// `shapeflow extrapolate` as a user runs it: one campaign at two resolutions in, results that
// `shapeflow fit` reads out; bad options refused before anything is written.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/math.hpp"
#include "correlations/campaign_results.hpp"
#include "correlations/correlation.hpp"
#include "tests/cli/run_command.hpp"

using namespace shapeflow;
using namespace shapeflow::correlations;
using shapeflow::test::run;

namespace {
std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("shapeflow_test_extrapolate_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
// Zastawny's AR 2.5 correlation as a campaign at d_eq/h = cells would measure it, were the grid
// errors of C_L and C_T first order (-2 h/d and +1.5 h/d of their values) and C_D's fourth.
std::filesystem::path campaign_at(const std::filesystem::path& dir, double cells) {
  auto z = open_correlation("zastawny2012/ellipsoid-ar2.5");
  CampaignResults r{"spheroid", 2.5, 1.0, fmt::format("ar2.5 at {:g}", cells), "test", {}, {}};
  const double h = 1 / cells;
  for (double re : {0.1, 1.0, 10.0, 100.0, 300.0})
    for (double phi : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0}) {
      const Coefficients c = z->at(re, phi * pi / 180);
      r.translation.push_back({re,
                               phi,
                               c.cd * (1 + 10 * std::pow(h, 4)),
                               c.cl * (1 - 2 * h),
                               c.ct * (1 + 1.5 * h),
                               0,
                               0,
                               0,
                               true,
                               cells,
                               {fmt::format("re{:g}_phi{:g}", re, phi), "hash", "test"}});
    }
  const auto path = dir / fmt::format("results{:g}.csv", cells);
  write_results_csv(path, r);
  return path;
}
}  // namespace

TEST(ExtrapolateCommand, RemovesAFirstOrderErrorAndFitReadsTheResult) {
  const auto dir = fresh_dir("ok");
  const auto fine = campaign_at(dir, 16), coarse = campaign_at(dir, 12);
  const auto out = dir / "extrapolated" / "results.h5";
  const auto r = run("extrapolate " + fine.string() + " " + coarse.string() + " -o " +
                     out.string() + " --order CL=1 --order CT=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("35 translation and 0 rotation points extrapolated (0 left out)"),
            std::string::npos)
      << r.output;
  ASSERT_TRUE(std::filesystem::exists(out));
  const auto csv = read_results(dir / "extrapolated" / "results.csv");
  auto z = open_correlation("zastawny2012/ellipsoid-ar2.5");
  for (const auto& p : csv.translation) {
    const Coefficients c = z->at(p.re, p.phi_deg * pi / 180);
    EXPECT_NEAR(p.cl, c.cl, 1e-12 * (1 + std::abs(c.cl))) << p.provenance.point;
    EXPECT_NEAR(p.ct, c.ct, 1e-12 * (1 + std::abs(c.ct))) << p.provenance.point;
    EXPECT_EQ(p.cd, c.cd * (1 + 10 * std::pow(1.0 / 16, 4)));  // not extrapolated
  }
  std::ifstream report_file(dir / "extrapolated" / "results.report.json");
  const auto report = nlohmann::json::parse(report_file);
  EXPECT_EQ(report["orders"]["CT"].get<double>(), 1.0);
  EXPECT_FALSE(report["largest_correction"].contains("CD"));

  const auto fit = run("fit " + out.string() + " -o " + (dir / "table.h5").string());
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  std::filesystem::remove_all(dir);
}

TEST(ExtrapolateCommand, BadOptionsAreRefusedBeforeAnythingIsWritten) {
  const auto dir = fresh_dir("bad");
  const auto fine = campaign_at(dir, 16), coarse = campaign_at(dir, 12);
  const auto out = dir / "out.h5";
  const std::string files = fine.string() + " " + coarse.string() + " -o " + out.string();

  auto r = run("extrapolate " + files + " --order CX=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--order CX=1: expected COEFFICIENT=ORDER with CD, CL, CT or CR"),
            std::string::npos)
      << r.output;
  r = run("extrapolate " + files + " --order CT=-1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("the order \"-1\" is not a number in (0, 8]"), std::string::npos)
      << r.output;
  // The coarse campaign first: refused, naming the point.
  r = run("extrapolate " + coarse.string() + " " + fine.string() + " -o " + out.string() +
          " --order CT=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("point re0.1_phi0: d_eq/h is 12 in the fine campaign and 16"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.csv"));
  std::filesystem::remove_all(dir);
}
