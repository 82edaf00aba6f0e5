// shapeflow: one executable, one subcommand per stage of the pipeline. No physics here.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "core/runtime/log.hpp"
#include "core/runtime/runtime.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  using namespace shapeflow;
  // Arguments after a lone "--" go to PETSc's options database (e.g. -- -ksp_type cg).
  std::vector<std::string> ours, petsc;
  bool to_petsc = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--" && !to_petsc)
      to_petsc = true;
    else
      (to_petsc ? petsc : ours).push_back(a);
  }

  CLI::App app{"shapeflow: from a particle shape's resolved DNS to correlations to CFD/DEM runs",
               "shapeflow"};
  app.set_version_flag("--version", code_version());
  app.require_subcommand(1);
  std::vector<cli::Command> commands{
      cli::register_shape_command(app),       cli::register_dem_command(app),
      cli::register_ibm_command(app),         cli::register_sweep_command(app),
      cli::register_fit_command(app),         cli::register_extrapolate_command(app),
      cli::register_correlation_command(app), cli::register_channel_command(app),
      cli::register_bed_command(app)};

  std::vector<std::string> reversed(ours.rbegin(), ours.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  int rank = 0;
  try {
    Runtime runtime(petsc);
    rank = Runtime::rank();
    configure_logging(rank, Runtime::size());
    for (auto& command : commands) {
      if (!command.app->parsed()) continue;
      try {
        return command.run();
      } catch (const InputError& e) {
        // The same on every rank: they all stop, and one message is enough. The others wait
        // for it: a rank that exits first makes mpirun stop the job, rank 0's message unprinted.
        if (rank == 0) {
          std::fprintf(stderr, "shapeflow: error: %s\n", e.what());
          std::fflush(stderr);
        }
        if (Runtime::size() > 1) MPI_Barrier(MPI_COMM_WORLD);
        return 2;
      } catch (const std::exception& e) {
        // A failure on one rank (an instability, a particle through a wall) leaves the others
        // waiting in a collective: stop them all, as LAMMPS's error->one does.
        if (Runtime::size() > 1) {
          std::fprintf(stderr, "shapeflow: error on rank %d: %s\n", rank, e.what());
          std::fflush(stderr);
          MPI_Abort(MPI_COMM_WORLD, 1);
        }
        throw;
      }
    }
  } catch (const InputError& e) {
    // Every rank read the same input; one message is enough.
    if (rank == 0) std::fprintf(stderr, "shapeflow: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shapeflow: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
