// Time per cell-step of the flow solver, split into momentum, IBM forcing and Poisson, with the
// Poisson iteration counts (docs/performance.md). Cases:
//   channel  128 x 64 x 64, periodic in x and z, walls in y, driven by a body force (the CaNS
//            anchor of issue 4's benchmark);
//   sphere   a sphere of d = 1 at Re = 100 in [-1, 5] x [-1, 1]^2 at h = 0.08, stretched to
//            [-10, 10]^3 (ratios 1.04 in x, 1.3 in y and z), inflow, convective outflow, slip
//            sides: the PetIBM anchor (150 x 53 x 53 = 421,350 cells there), dt = 0.02.
// Usage: bench_flow [channel|channel-cn|sphere] [STEPS] [-- PETSc options]; run under
// mpirun -n 2 too.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/runtime/runtime.hpp"
#include "core/shapes/primitives.hpp"
#include "ibm/direct_forcing.hpp"

using namespace shapeflow;

namespace {
// STREAM's triad a = b + s c on every rank at once (arrays of 16 Mi doubles, well past the
// caches; the best of five), summed over the ranks: the machine's memory bandwidth in bytes/s.
double stream_triad_bandwidth() {
  const std::size_t n = std::size_t(1) << 24;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  double best = 1e300;
  for (int repeat = 0; repeat < 5; ++repeat) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double start = MPI_Wtime();
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
    double elapsed = MPI_Wtime() - start, slowest = 0;
    MPI_Allreduce(&elapsed, &slowest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    best = std::min(best, slowest);
  }
  volatile double keep = a[n / 2];  // the loop must not be optimised away
  (void)keep;
  return 3.0 * sizeof(double) * double(n) * Runtime::size() / best;
}

void report(const char* name, const flow::NavierStokes& solver, long cells, int steps) {
  const auto& t = solver.timings();
  double local[5] = {t.momentum, t.forcing, t.poisson, t.other, t.total()}, worst[5];
  MPI_Reduce(local, worst, 5, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (Runtime::rank() != 0) return;
  const double per = 1.0 / (double(cells) * steps);
  std::printf(
      "%s: %ld cells, %d steps on %d ranks: %.3e s per cell-step (momentum %.3e, IBM "
      "%.3e, Poisson %.3e, other %.3e); Poisson %.1f iterations per step\n",
      name, cells, steps, Runtime::size(), worst[4] * per, worst[0] * per, worst[1] * per,
      worst[2] * per, worst[3] * per, double(t.poisson_iterations) / steps);
}

// The step against the memory bound: in its time STREAM's triad moves this many bytes per cell.
// A stencil code moves some hundreds of bytes per cell-step (each of the ~20 fields read or
// written once is 8 bytes), so a figure near that is bandwidth bound and one far above is not.
void report_bandwidth(double seconds_per_cell_step) {
  const double bandwidth = stream_triad_bandwidth();
  if (Runtime::rank() != 0) return;
  std::printf(
      "STREAM triad in the same run: %.2f GB/s over %d ranks; the step takes the time of "
      "moving %.0f bytes per cell at that rate\n",
      bandwidth / 1e9, Runtime::size(), seconds_per_cell_step * bandwidth);
}

double seconds_per_cell_step(const flow::NavierStokes& solver, long cells, int steps) {
  double local = solver.timings().total(), worst = 0;
  MPI_Allreduce(&local, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return worst / (double(cells) * steps);
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> petsc;
  int k = 1;
  std::string which = "channel";
  int steps = 20;
  if (k < argc && std::strcmp(argv[k], "--") != 0) which = argv[k++];
  if (k < argc && std::strcmp(argv[k], "--") != 0) steps = std::atoi(argv[k++]);
  if (k < argc && std::strcmp(argv[k], "--") == 0)
    for (++k; k < argc; ++k) petsc.push_back(argv[k]);
  Runtime runtime(petsc);
  try {
    if (which == "channel" || which == "channel-cn") {
      flow::Boundaries b = flow::Boundaries::all_periodic();
      b.side[1][0] = flow::BoundaryCondition::wall();
      b.side[1][1] = flow::BoundaryCondition::wall();
      const flow::StaggeredGrid grid(
          PETSC_COMM_WORLD,
          {flow::Axis::uniform(0, 4 * pi, 128, true), flow::Axis::uniform(0, 2, 64),
           flow::Axis::uniform(0, 2 * pi, 64, true)},
          b);
      // The viscous term explicit, as CaNS's default (viscous number 0.069 here); "channel-cn"
      // takes Crank-Nicolson.
      const auto viscous = which == "channel-cn" ? flow::FlowSettings::Viscous::crank_nicolson
                                                 : flow::FlowSettings::Viscous::explicit_ab2;
      flow::NavierStokes solver(grid, {.viscosity = 1.0 / 180,
                                       .time_step = 0.01,
                                       .body_force = Vec3(1, 0, 0),
                                       .viscous = viscous});
      solver.set_velocity([](const Vec3& x) {
        return Vec3(1.5 * x.y() * (2 - x.y()) + 0.1 * std::sin(x.z()), 0.05 * std::sin(x.x()), 0);
      });
      for (int i = 0; i < steps; ++i) solver.step();
      report("channel", solver, grid.cell_count(), steps);
      report_bandwidth(seconds_per_cell_step(solver, grid.cell_count(), steps));
    } else if (which == "sphere") {
      const double h = 0.08;
      flow::Boundaries b;
      b.side[0][0] = flow::BoundaryCondition::inflow(Vec3(1, 0, 0));
      b.side[0][1] = flow::BoundaryCondition::outflow(Vec3(1, 0, 0));
      for (int d = 1; d < 3; ++d) b.side[d][0] = b.side[d][1] = flow::BoundaryCondition::slip();
      const flow::StaggeredGrid grid(PETSC_COMM_WORLD,
                                     {flow::Axis::stretched(-10, 10, -1, 5, h, 1.04),
                                      flow::Axis::stretched(-10, 10, -1, 1, h, 1.3),
                                      flow::Axis::stretched(-10, 10, -1, 1, h, 1.3)},
                                     b);
      ibm::ImmersedBody body = ibm::ImmersedBody::of(std::make_shared<Sphere>(0.5), h, 0.3 * h);
      ibm::DirectForcing solver(grid, {.viscosity = 0.01, .time_step = 0.02}, body, "roma3", {});
      solver.set_velocity([](const Vec3&) { return Vec3(1, 0, 0); });
      for (int i = 0; i < steps; ++i) solver.step();
      report("sphere", solver, grid.cell_count(), steps);
      report_bandwidth(seconds_per_cell_step(solver, grid.cell_count(), steps));
      if (Runtime::rank() == 0)
        std::printf("sphere: grid %d x %d x %d, C_D after %d steps %.4f\n", grid.cells(0),
                    grid.cells(1), grid.cells(2), steps, solver.loads().force.x() / (0.5 * pi / 4));
    } else {
      throw Error("unknown case " + which + "; the cases are channel, sphere");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_flow: %s\n", e.what());
    return 1;
  }
  return 0;
}
