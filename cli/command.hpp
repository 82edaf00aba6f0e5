#pragma once
// What every subcommand shares: a case file, `-o DIR`, `--set key=value`, `--print-config`.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/input/case_file.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::cli {

struct CommonOptions {
  std::string case_file;
  std::string output_dir;
  std::vector<std::string> overrides;
  bool print_config = false;
};

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

void add_common_options(CLI::App& command, CommonOptions& options);

// Prepares the output folder once the case is valid: creates it and removes a previous
// summary.json, so that an interrupted re-run never looks finished.
std::filesystem::path prepare_output_dir(const CommonOptions& options);

// --initial-flow: the flow of another run's checkpoint on the same grid, the clock at zero.
void start_flow_from(flow::NavierStokes& flow, const std::string& checkpoint);

// The resolved case without its [run] and [output] sections: what a restart may not change.
std::string case_without_run_and_output(const std::string& resolved_toml);

Command register_shape_command(CLI::App& app);
Command register_dem_command(CLI::App& app);
Command register_ibm_command(CLI::App& app);
Command register_correlation_command(CLI::App& app);
Command register_fit_command(CLI::App& app);
Command register_sweep_command(CLI::App& app);
Command register_channel_command(CLI::App& app);

}  // namespace shapeflow::cli
