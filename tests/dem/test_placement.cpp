// The lattice placement (dem/placement.cpp): exact without jitter, whatever the seed; with it,
// each particle moved from its site by a uniform draw within half the gap its neighbours leave,
// none touching another, and another seed another placement (the seed ensembles of
// studies/fluidized-bed/investigations.md, "Three placements").
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "core/shapes/primitives.hpp"
#include "dem/dem_case.hpp"
#include "dem/placement.hpp"
#include "tests/core/shapes/mesh_fixtures.hpp"

namespace shapeflow::dem {
namespace {

// Upright spheroids (AR 2.5, d_eq 4 mm: 2.95 mm wide, 7.37 mm long, four spheres) 10 mm apart:
// gaps of about 7 mm across and 2.7 mm along their axes.
const std::string upright = R"(
[dem]
time_step = 1e-5
end_time = 0.1

[domain]
lower = [0.0, 0.0, 0.0]
upper = [0.03, 0.03, 0.06]

[materials.soft]
youngs_modulus = 5.0e6
poisson_ratio = 0.45
restitution = 0.3
friction = 0.5

[types.rods]
shape = { kind = "spheroid", d_eq = 4.0e-3, aspect_ratio = 2.5 }
material = "soft"
density = 2500.0
spheres = 4
count = 40
placement = "lattice"
orientation = "aligned"
lattice_spacing = 0.01
)";

// The case's type, as build_dem makes it.
const ParticleType& rods() {
  static const ParticleType type =
      make_particle_type("rods", Spheroid::from_d_eq(4e-3, 2.5), 4, 2500.0, 0);
  return type;
}

Case load(const std::vector<std::string>& overrides) {
  const auto dir = test::fresh_temp_dir("placement");
  std::ofstream(dir / "case.toml") << upright;
  const CaseFile file = CaseFile::load(dir / "case.toml", overrides);
  Schema schema;
  declare_dem_keys(schema, file);
  return file.validate(schema);
}

std::vector<Vec3> place(const std::vector<std::string>& overrides) {
  const Case c = load(overrides);
  const std::vector<ParticleType> types{rods()};
  Placement placement(types, std::uint64_t(c.integer("dem.seed")));
  Particles particles;
  placement.place(c, "types.rods.", 0, Domain{c.vec3("domain.lower"), c.vec3("domain.upper"), {}},
                  particles);
  return particles.position;
}

// Half the room an upright rod takes along each axis: its spheres' extent.
Vec3 extent() {
  Vec3 e = Vec3::Zero();
  for (const SubSphere& s : rods().spheres)
    e = e.cwiseMax(s.centre.cwiseAbs() + Vec3::Constant(s.radius));
  return e;
}

TEST(Placement, WithoutJitterTheLatticeIsExactWhateverTheSeed) {
  const auto first = place({}), second = place({"dem.seed=7"});
  ASSERT_EQ(first.size(), 40u);
  EXPECT_EQ(first, second);
  // Sites at (i + 1/2) 10 mm from the corner, three to a row across 30 mm.
  EXPECT_NEAR(first[0].x(), 0.005, 1e-15);
  EXPECT_NEAR(first[1].x(), 0.015, 1e-15);
  EXPECT_NEAR(first[3].y(), 0.015, 1e-15);
  EXPECT_NEAR(first[9].z(), 0.015, 1e-15);
}

TEST(Placement, JitterMovesEachParticleWithinHalfTheGapAndKeepsThemApart) {
  const auto sites = place({});
  const auto moved = place({"types.rods.lattice_jitter=1", "dem.seed=3"});
  ASSERT_EQ(moved.size(), sites.size());
  const Vec3 reach = (Vec3::Constant(0.01) - 2 * extent()) / 2;
  ASSERT_GT(reach.minCoeff(), 1e-3);  // the case leaves a gap along every axis
  double share = 0, largest = 0;
  for (std::size_t i = 0; i < sites.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      const double d = std::abs(moved[i][a] - sites[i][a]) / reach[a];
      EXPECT_LE(d, 1 + 1e-12) << "particle " << i << ", axis " << a;
      share += d / (3.0 * double(sites.size()));
      largest = std::max(largest, d);
    }
  // Uniform draws over the whole reach: the mean |d| / reach of 120 draws is 1/2, with a
  // standard deviation of 0.026 (the tolerance is five of them), and the largest near 1.
  EXPECT_NEAR(share, 0.5, 0.13);
  EXPECT_GT(largest, 0.9);
  // No sphere of one rod reaches into another's.
  for (std::size_t i = 0; i < moved.size(); ++i)
    for (std::size_t j = i + 1; j < moved.size(); ++j)
      for (const SubSphere& p : rods().spheres)
        for (const SubSphere& q : rods().spheres)
          EXPECT_GE((moved[i] + p.centre - moved[j] - q.centre).norm(), p.radius + q.radius)
              << "rods " << i << " and " << j;
}

TEST(Placement, AnotherSeedGivesAnotherJitteredLatticeAndTheSameSeedTheSame) {
  const auto seed3 = place({"types.rods.lattice_jitter=0.5", "dem.seed=3"});
  EXPECT_EQ(seed3, place({"types.rods.lattice_jitter=0.5", "dem.seed=3"}));
  const auto seed4 = place({"types.rods.lattice_jitter=0.5", "dem.seed=4"});
  for (std::size_t i = 0; i < seed3.size(); ++i) EXPECT_NE(seed3[i], seed4[i]) << "particle " << i;
}

TEST(Placement, RefusesAJitterBeyondTheGap) {
  try {
    load({"types.rods.lattice_jitter=1.5"});
    FAIL() << "a jitter of 1.5 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("types.rods.lattice_jitter"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace shapeflow::dem
