// Direct forcing with self-scaling weights on a fixed sphere (d = 1) in a periodic box with a
// uniform stream, d/h = 8:
//  (a) with markers twice as dense as the grid, the classical weights (marker volume h^3) make
//      the forcing iteration diverge; the self-scaled weights stay stable;
//  (b) the slip at the markers falls below 1% of the stream speed (after the forcing passes) and
//      below 5% after the projection, at the grid's own marker spacing and at half of it.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cstdio>

#include "core/shapes/primitives.hpp"
#include "ibm/direct_forcing.hpp"
#include "periodic_cube.hpp"

namespace shapeflow::ibm {
namespace {

constexpr double h = 1.0 / 8, U = 1.0;

flow::StaggeredGrid periodic_box(MPI_Comm comm) {
  return test::periodic_cube(comm, 3.0, h);
}

struct Outcome {
  double slip_after_forcing = 0, slip = 0;
  bool diverged = false;
  std::string why;
};

Outcome run(double marker_spacing, const ForcingSettings& forcing, int steps) {
  const flow::StaggeredGrid grid = periodic_box(PETSC_COMM_WORLD);
  ImmersedBody body = ImmersedBody::of(std::make_shared<Sphere>(0.5), marker_spacing);
  DirectForcing solver(grid, {.viscosity = 0.05, .time_step = 0.4 * h / U}, body, "roma3", forcing);
  solver.set_velocity([](const Vec3&) { return Vec3(U, 0, 0); });
  Outcome r;
  try {
    for (int s = 0; s < steps; ++s) {
      solver.step();
      if (solver.slip_after_forcing() > 10 * U) throw Error("slip beyond 10 U");
    }
  } catch (const Error& e) {
    r.diverged = true;
    r.why = e.what();
  }
  r.slip_after_forcing = solver.slip_after_forcing();
  r.slip = solver.slip();
  return r;
}

// The stability bound: with self-scaling weights the spectral radius of B D is at most beta = 1
// at every marker spacing; with the classical weights (marker volume h^3) it grows with the
// number of markers under a kernel, past 2 at a third of the grid spacing, where the forcing
// passes multiply the slip instead of removing it.
TEST(DirectForcing, SelfScalingStaysStableWhereClassicalWeightsDiverge) {
  const flow::StaggeredGrid grid = periodic_box(PETSC_COMM_WORLD);
  for (const double spacing : {h, h / 2, h / 3}) {
    ImmersedBody body = ImmersedBody::of(std::make_shared<Sphere>(0.5), spacing);
    DirectForcing scaled(grid, {.viscosity = 0.05, .time_step = 0.05}, body, "roma3", {});
    DirectForcing classical(grid, {.viscosity = 0.05, .time_step = 0.05}, body, "roma3",
                            {.self_scaling = false});
    const double rho_scaled = scaled.forcing_spectral_radius(0);
    const double rho_classical = classical.forcing_spectral_radius(0);
    std::printf("markers at h / %.0f (%zu): spectral radius self-scaling %.4f, classical %.3f\n",
                h / spacing, body.size(), rho_scaled, rho_classical);
    EXPECT_LE(rho_scaled, 1.0 + 1e-9);
    EXPECT_GT(rho_scaled, 0.5) << "as strong as stability allows";
    if (spacing < h / 2.5) {
      EXPECT_GT(rho_classical, 2.0);
    }
  }
  const Outcome bad = run(h / 3, {.iterations = 8, .self_scaling = false}, 3);
  std::printf("classical weights, markers at h/3: %s, slip / U %.3g\n",
              bad.diverged ? bad.why.c_str() : "no stop", bad.slip_after_forcing / U);
  EXPECT_TRUE(bad.diverged || bad.slip_after_forcing > 10 * U);
  const Outcome good = run(h / 3, {.iterations = 8}, 3);
  std::printf(
      "self-scaling weights, markers at h/3: slip / U %.3g after forcing, %.3g after "
      "projection\n",
      good.slip_after_forcing / U, good.slip / U);
  EXPECT_FALSE(good.diverged) << good.why;
  EXPECT_LT(good.slip_after_forcing, 0.05 * U);
}

TEST(DirectForcing, SlipFallsBelowAStatedFractionOfTheStream) {
  for (const double spacing : {h, h / 2}) {
    const Outcome r = run(spacing, ForcingSettings{}, 20);
    std::printf("markers at %.3g h: slip / U %.2e after forcing, %.2e after projection\n",
                spacing / h, r.slip_after_forcing / U, r.slip / U);
    ASSERT_FALSE(r.diverged) << r.why;
    EXPECT_LT(r.slip_after_forcing, 0.01 * U);
    EXPECT_LT(r.slip, 0.05 * U);
  }
}

}  // namespace
}  // namespace shapeflow::ibm
