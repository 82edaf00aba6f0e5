// The distributor's inflow pattern (coupling/distributor.hpp): whatever the amplitude and the
// seed, the plate passes exactly the superficial flux U A (the pattern's zero mean, to rounding)
// and deviates from U by a U in the root mean square (its unit spread, to rounding); zero
// amplitude is the exactly uniform plate; the pattern is the same on every call and every rank
// (it depends on the cell, not on who asks).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "coupling/distributor.hpp"

namespace shapeflow::coupling {
namespace {

// The fluidized bed's plate, 90 x 8 mm in 30 x 3 cells, and a stretched one.
const flow::Axis width = flow::Axis::uniform(0, 0.09, 30), depth = flow::Axis::uniform(0, 0.008, 3);
const flow::Axis stretched = flow::Axis::stretched(0, 0.09, 0.03, 0.06, 0.002, 1.2);

struct Moments {
  double flux, area, rms;
};

Moments moments(const DistributorPattern& p, const flow::Axis& x, const flow::Axis& y, double u) {
  Moments m{0, 0, 0};
  for (int j = 0; j < y.cells(); ++j)
    for (int i = 0; i < x.cells(); ++i) {
      const double a = x.width(i) * y.width(j), w = p.velocity_at(x.centre(i), y.centre(j));
      m.flux += a * w;
      m.area += a;
      m.rms += a * (w / u - 1) * (w / u - 1);
    }
  m.rms = std::sqrt(m.rms / m.area);
  return m;
}

TEST(DistributorPattern, PassesTheSuperficialFluxWithTheGivenSpread) {
  for (const flow::Axis* x : {&width, &stretched})
    for (double a : {0.05, 0.2, 0.4})
      for (std::uint64_t seed : {1, 7, 12345}) {
        const DistributorPattern p(*x, depth, 0.9, a, seed);
        const Moments m = moments(p, *x, depth, 0.9);
        EXPECT_NEAR(m.flux, 0.9 * m.area, 1e-14 * 0.9 * m.area) << a << " " << seed;
        EXPECT_NEAR(m.rms, a, 1e-12) << a << " " << seed;
        for (int j = 0; j < depth.cells(); ++j)
          for (int i = 0; i < x->cells(); ++i) {
            EXPECT_GE(p.velocity_at(x->centre(i), depth.centre(j)), 0.1 * 0.9);
            EXPECT_EQ(p.velocity_at(x->centre(i), depth.centre(j)),
                      0.9 * (1 + a * p.relative_deviation(i, j)));
          }
      }
}

TEST(DistributorPattern, ZeroAmplitudeIsTheUniformPlate) {
  const DistributorPattern p(width, depth, 0.9, 0.0, 3);
  for (double x : {0.0, 0.001, 0.045, 0.09})
    for (double y : {0.0, 0.004, 0.008}) EXPECT_EQ(p.velocity_at(x, y), 0.9);
  EXPECT_FALSE(p.inflow().profile);
  EXPECT_EQ(p.inflow().velocity.z(), 0.9);
}

TEST(DistributorPattern, IsOneValuePerCellTheSameOnEveryCallAndAnotherForAnotherSeed) {
  const DistributorPattern p(width, depth, 0.9, 0.2, 1), again(width, depth, 0.9, 0.2, 1),
      other(width, depth, 0.9, 0.2, 2);
  int differ = 0;
  for (int j = 0; j < depth.cells(); ++j)
    for (int i = 0; i < width.cells(); ++i) {
      const double inside = p.velocity_at(width.face(i) + 1e-6, depth.centre(j));
      EXPECT_EQ(inside, p.velocity_at(width.face(i + 1) - 1e-6, depth.centre(j)));
      EXPECT_EQ(inside, again.velocity_at(width.centre(i), depth.centre(j)));
      differ += inside != other.velocity_at(width.centre(i), depth.centre(j));
    }
  EXPECT_EQ(differ, width.cells() * depth.cells());
  // Ghost faces beyond the side walls take the nearest cell's value.
  EXPECT_EQ(p.velocity_at(-0.002, depth.centre(1)),
            p.velocity_at(width.centre(0), depth.centre(1)));
  EXPECT_EQ(p.velocity_at(0.1, 0.01), p.velocity_at(width.centre(29), depth.centre(2)));
  // The side condition carries the mean and the pattern, normal to the plate.
  const flow::BoundaryCondition bc = p.inflow();
  EXPECT_EQ(bc.kind, flow::BoundaryKind::inflow);
  EXPECT_EQ(bc.velocity.z(), 0.9);
  const Vec3 at(width.centre(4), depth.centre(2), 0);
  EXPECT_EQ(bc.value_at(at).z(), p.velocity_at(at.x(), at.y()));
  EXPECT_EQ(bc.value_at(at).x(), 0.0);
  EXPECT_EQ(bc.value_at(at).y(), 0.0);
}

TEST(DistributorPattern, RefusesAnAmplitudeOutsideZeroToOneHalf) {
  EXPECT_THROW(DistributorPattern(width, depth, 0.9, -0.1, 1), Error);
  EXPECT_THROW(DistributorPattern(width, depth, 0.9, 0.6, 1), Error);
}

// At the largest amplitude some plates would leave a cell nearly closed: those are refused, and
// every plate accepted keeps each cell at 10% of the mean or more.
TEST(DistributorPattern, RefusesAPlateThatNearlyClosesACell) {
  int refused = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) try {
      const DistributorPattern p(width, depth, 0.9, 0.5, seed);
      for (int j = 0; j < depth.cells(); ++j)
        for (int i = 0; i < width.cells(); ++i)
          EXPECT_GE(p.velocity_at(width.centre(i), depth.centre(j)), 0.09) << seed;
    } catch (const Error& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("another seed"), std::string::npos) << e.what();
    }
  std::printf("plates refused at nonuniformity 0.5: %d of 20\n", refused);
  EXPECT_GT(refused, 0);
  EXPECT_LT(refused, 20);
}

}  // namespace
}  // namespace shapeflow::coupling
