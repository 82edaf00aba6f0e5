// A multi-sphere spheroid (aspect ratio 2.5, 8 spheres) dropped on a plane at 100 random
// orientations: with several sub-sphere contacts the restitution depends on the orientation, but
// no drop may gain energy. With SHAPEFLOW_CLUMP_DROPS_CSV set, the drops are written to that file
// for studies/dem/plot_clump_drops.py (the figure of docs/dem.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>

#include "core/shapes/primitives.hpp"
#include "dem/placement.hpp"
#include "dem/system.hpp"

namespace shapeflow::dem {
namespace {

TEST(ClumpImpacts, NoDropGainsEnergy) {
  const Material m{
      .youngs_modulus = 5e7, .poisson_ratio = 0.3, .restitution = 0.8, .friction = 0.3};
  const ParticleType type = make_particle_type("rod", Spheroid::from_d_eq(4e-3, 2.5), 8, 2500.0, 0);
  std::mt19937_64 random(2026);
  double e_min = 1e300, e_max = 0, e_mean = 0;
  const double speed = 0.5;
  std::ofstream csv;
  if (const char* path = std::getenv("SHAPEFLOW_CLUMP_DROPS_CSV")) {
    csv.open(path);
    csv << "drop,tilt_deg,restitution,spin,energy_ratio\n";
  }
  for (int drop = 0; drop < 100; ++drop) {
    const Quat q = random_orientation(random);
    double lowest = 1e300;
    for (const auto& s : type.spheres) lowest = std::min(lowest, (q * s.centre).z() - s.radius);
    DemSettings settings;
    settings.time_step = 5e-8;
    DemSystem system({type}, {m}, {{"floor", Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), 0}},
                     Domain{Vec3::Constant(-0.05), Vec3::Constant(0.05), {false, false, false}},
                     make_normal_model("walton_braun"), make_rotation_integrator("seelen_2016"),
                     settings);
    system.particles.add(drop, 0, Vec3(0, 0, -lowest + 1e-7), Vec3(0, 0, -speed), q);
    system.initialise();
    const double before = system.energies().translational;
    bool touched = false;
    for (long n = 0; n < 2'000'000; ++n) {
      system.step();
      if (system.contacts() > 0)
        touched = true;
      else if (touched && system.particles.velocity[0].z() > 0)
        break;
    }
    ASSERT_TRUE(touched);
    const Energies after = system.energies();
    EXPECT_LE(after.translational + after.rotational, before * (1 + 1e-6)) << "drop " << drop;
    const double e = system.particles.velocity[0].z() / speed;
    if (csv.is_open()) {
      // Tilt of the symmetry axis from the vertical; spin as omega d_eq / (2 v_impact).
      const double tilt = std::acos(std::abs((q * Vec3::UnitZ()).z())) * 180 / pi;
      const double spin = system.omega_world(0).norm() * 4e-3 / (2 * speed);
      csv << drop << ',' << tilt << ',' << e << ',' << spin << ','
          << (after.translational + after.rotational) / before << '\n';
    }
    e_min = std::min(e_min, e);
    e_max = std::max(e_max, e);
    e_mean += e / 100;
  }
  std::printf(
      "centre-of-mass restitution over 100 orientations: mean %.3f, min %.3f, max %.3f "
      "(sub-sphere input 0.8)\n",
      e_mean, e_min, e_max);
  EXPECT_LE(e_max, 1.0);
}

}  // namespace
}  // namespace shapeflow::dem
