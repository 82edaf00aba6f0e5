// coupling/forces/forces_only: a spheroid at an angle to the stream keeps its drag, lift and
// pressure-gradient force and loses its pitching torque.
#include <gtest/gtest.h>

#include "correlations/correlation.hpp"
#include "coupling/forces/correlation_loads.hpp"
#include "coupling/forces/forces_only.hpp"

namespace shapeflow::coupling {
namespace {

TEST(ForcesOnly, KeepsTheForcesAndDropsTheTorques) {
  const FluidProperties air{.density = 1.2, .viscosity = 1.8e-5};
  const auto full = std::make_shared<CorrelationLoads>(
      correlations::open_correlation("zastawny2012/ellipsoid-ar2.5"),
      PointParticleShape{.d_eq = 1e-3}, air, false);  // the built-in has no C_R
  const ForcesOnly forces(full);
  FluidAtParticle fluid;
  fluid.velocity = Vec3(0.5, 0, 0);
  fluid.vorticity = Vec3(0, 0, 40);
  fluid.pressure_gradient = Vec3(-3, 0, 0);
  ParticleMotion particle;
  particle.orientation = Quat(Eigen::AngleAxisd(pi / 6, Vec3::UnitY()));  // 60 deg to the stream
  correlations::RangeCounters counters;
  const HydrodynamicLoads a = full->loads(fluid, particle, counters),
                          b = forces.loads(fluid, particle, counters);
  ASSERT_GT(a.pitching.norm(), 0);  // the full model has torques to drop
  EXPECT_EQ(b.force(), a.force());
  EXPECT_EQ(b.torque(), Vec3::Zero());
}

}  // namespace
}  // namespace shapeflow::coupling
