// `shapeflow extrapolate FINE COARSE -o OUT.h5 --order CT=1`: one campaign's results at two
// resolutions, extrapolated to zero cell size (correlations/grid_extrapolation.hpp), written as
// campaign results again so that `shapeflow fit` reads them like any others.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/summary_json.hpp"
#include "core/runtime/runtime.hpp"
#include "correlations/campaign_results.hpp"
#include "correlations/grid_extrapolation.hpp"

namespace shapeflow::cli {

namespace {

struct ExtrapolateCommandOptions {
  std::string fine, coarse, output;
  std::vector<std::string> orders;
};

// "CT=1" into the order of C_T; anything else is an input error naming the option.
correlations::ExtrapolationOrders parse_orders(const std::vector<std::string>& items) {
  correlations::ExtrapolationOrders orders;
  for (const auto& item : items) {
    const auto equals = item.find('=');
    const std::string name = item.substr(0, equals);
    std::optional<double>* slot = name == "CD"   ? &orders.cd
                                  : name == "CL" ? &orders.cl
                                  : name == "CT" ? &orders.ct
                                  : name == "CR" ? &orders.cr
                                                 : nullptr;
    if (equals == std::string::npos || !slot)
      throw InputError(fmt::format(
          "--order {}: expected COEFFICIENT=ORDER with CD, CL, CT or CR (e.g. --order CT=1)",
          item));
    const std::string value = item.substr(equals + 1);
    try {
      std::size_t used = 0;
      const double p = std::stod(value, &used);
      if (used != value.size() || !(p > 0 && p <= 8)) throw std::invalid_argument("");
      *slot = p;
    } catch (const std::exception&) {
      throw InputError(
          fmt::format("--order {}: the order \"{}\" is not a number in (0, 8]", item, value));
    }
  }
  return orders;
}

Json report_of(const ExtrapolateCommandOptions& o, const correlations::ExtrapolatedResults& e,
               const correlations::ExtrapolationOrders& orders) {
  Json report = provenance("extrapolate", o.fine);
  report["fine"] = o.fine;
  report["coarse"] = o.coarse;
  Json order_json = Json::object();
  auto add = [&](const char* name, const std::optional<double>& p) {
    if (p) order_json[name] = *p;
  };
  add("CD", orders.cd);
  add("CL", orders.cl);
  add("CT", orders.ct);
  add("CR", orders.cr);
  report["orders"] = order_json;
  report["translation_points"] = e.results.translation.size();
  report["rotation_points"] = e.results.rotation.size();
  report["unmatched"] = e.unmatched;
  Json largest = Json::object();
  for (const auto& l : e.largest)
    largest[l.coefficient] = {{"point", l.point},
                              {"fine", l.fine},
                              {"coarse", l.coarse},
                              {"extrapolated", l.extrapolated}};
  report["largest_correction"] = largest;
  return report;
}

int run_extrapolate(const ExtrapolateCommandOptions& o) {
  const auto orders = parse_orders(o.orders);
  const std::filesystem::path h5(o.output);
  if (h5.extension() != ".h5")
    throw InputError("-o " + o.output + ": the extrapolated results are written as FILE.h5");
  const auto fine = correlations::read_results(o.fine);
  const auto coarse = correlations::read_results(o.coarse);
  const auto extrapolated = correlations::extrapolate_results(fine, coarse, orders);
  for (const auto& point : extrapolated.unmatched)
    spdlog::warn("{} has no twin in the other campaign and is left out", point);
  if (Runtime::rank() != 0) return 0;

  if (h5.has_parent_path()) std::filesystem::create_directories(h5.parent_path());
  auto csv = h5, report_path = h5;
  csv.replace_extension(".csv");
  report_path.replace_extension(".report.json");
  correlations::write_results_h5(h5, extrapolated.results);
  correlations::write_results_csv(csv, extrapolated.results);
  write_text_atomically(report_path, report_of(o, extrapolated, orders).dump(2) + "\n");

  std::cout << fmt::format("{} translation and {} rotation points extrapolated ({} left out)\n",
                           extrapolated.results.translation.size(),
                           extrapolated.results.rotation.size(), extrapolated.unmatched.size());
  for (const auto& l : extrapolated.largest)
    std::cout << fmt::format(
        "  {}: largest correction at {}: {:.6g} (fine) and {:.6g} (coarse) "
        "to {:.6g}\n",
        l.coefficient, l.point, l.fine, l.coarse, l.extrapolated);
  std::cout << fmt::format("wrote {}, {} and {}\n", h5.string(), csv.string(),
                           report_path.string());
  return 0;
}

}  // namespace

Command register_extrapolate_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "extrapolate", "extrapolate a campaign run at two resolutions to zero cell size");
  auto o = std::make_shared<ExtrapolateCommandOptions>();
  command->add_option("FINE", o->fine, "results.h5 or results.csv of the finer campaign")
      ->required();
  command->add_option("COARSE", o->coarse, "results of the same campaign on a coarser grid")
      ->required();
  command->add_option("-o,--output", o->output, "the results file to write (OUT.h5; OUT.csv too)")
      ->required();
  command
      ->add_option("--order", o->orders,
                   "COEFFICIENT=ORDER, the order of convergence of CD, CL, CT or CR from a grid "
                   "study; repeat for more; a coefficient without one keeps its fine value")
      ->required();
  return {command, [o] { return run_extrapolate(*o); }};
}

}  // namespace shapeflow::cli
