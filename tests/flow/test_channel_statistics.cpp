// flow/channel_statistics: plane and time averages of a channel flow against fields whose
// averages are known exactly on the grid: a Poiseuille profile has no fluctuations; a wave
// A sin(2 pi x / L) on it adds <u'u'> = A^2/2 (the mean of sin^2 over whole periods of uniform
// cells), and v = B sin(2 pi x / L) with it <u'v'> = A B / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "flow/channel_statistics.hpp"

namespace shapeflow::flow {
namespace {

TEST(ChannelStatistics, MeansAndStressesOfKnownFields) {
  Boundaries b = Boundaries::all_periodic();
  b.side[1][0] = b.side[1][1] = BoundaryCondition::wall();
  const StaggeredGrid grid(
      MPI_COMM_WORLD,
      {Axis::uniform(0, 2, 16, true), Axis::stretched(0, 1, 0.3, 0.7, 0.1, 1.2),
       Axis::uniform(0, 1, 4, true)},
      b);
  NavierStokes flow(grid, {.viscosity = 1e-3, .time_step = 1e-3});
  const double a = 0.1, bb = 0.05;
  auto profile = [](double y) { return 4 * y * (1 - y); };
  flow.set_velocity([&](const Vec3& x) {
    // Each component at its own nodes: u at x faces, v at y faces (the wave then reaches the cell
    // centre as the mean of two faces, exactly the same wave in x).
    return Vec3(profile(x.y()) + a * std::sin(pi * x.x()),
                bb * std::sin(pi * x.x()) * profile(x.y()), 0);
  });
  ChannelStatistics statistics(grid);
  statistics.accumulate(flow);
  statistics.accumulate(flow);
  EXPECT_EQ(statistics.samples(), 2);
  const ChannelProfile p = statistics.profile();
  // The u wave on x faces averaged to centres: a sin(pi x) cos(pi h / 2), h = 1/8.
  const double damp = std::cos(pi * 0.125 / 2);
  double worst = 0;
  for (std::size_t j = 0; j < p.y.size(); ++j) {
    const double y = p.y[j];
    // v at its two y faces around the centre, averaged.
    const double yl = grid.axis(1).face(int(j)), yu = grid.axis(1).face(int(j) + 1);
    const double v_amplitude = bb * 0.5 * (profile(yl) + profile(yu));
    worst = std::max({worst, std::abs(p.u[j] - profile(y)), std::abs(p.v[j]), std::abs(p.w[j]),
                      std::abs(p.uu[j] - 0.5 * a * a * damp * damp),
                      std::abs(p.vv[j] - 0.5 * v_amplitude * v_amplitude),
                      std::abs(p.uv[j] - 0.5 * a * damp * v_amplitude), std::abs(p.ww[j])});
  }
  EXPECT_LT(worst, 1e-12);
  // In wall units, from rank 0: one line per cell row and the header.
  const auto file = std::filesystem::temp_directory_path() / "shapeflow_channel_statistics.csv";
  statistics.write_csv(file, 1e-3, 0.05);
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    std::ifstream in(file);
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("y,y_plus,u,", 0), 0u) << header;
    int rows = 0;
    while (std::getline(in, line)) ++rows;
    EXPECT_EQ(rows, grid.cells(1));
  }
}

}  // namespace
}  // namespace shapeflow::flow
