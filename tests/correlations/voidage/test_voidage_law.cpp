// correlations/voidage/voidage_law: what every voidage law must do, and the laws side by side.
// Alone a particle feels its isolated drag (correction 1); crowding raises the drag monotonically;
// at phi = 0.4 in Stokes flow the fixed-bed laws lie within 20% of the Carman-Kozeny value
// 10 phi / eps^2 = 11.1 (Ergun's 150 gives 9.26, Beetstra 11.8, Tenneti 10.9); Di Felice's law,
// fitted to fluidization and sedimentation (Richardson-Zaki), gives 0.96 x 0.6^-3.7 = 6.35: the
// spread of the published laws, not an error.
#include <gtest/gtest.h>

#include <cmath>

#include "correlations/voidage/voidage_law.hpp"

namespace shapeflow::correlations {
namespace {

TEST(VoidageLaw, AParticleAloneFeelsItsIsolatedDrag) {
  for (const std::string& name : voidage_law_names()) {
    const VoidageLawPtr law = make_voidage_law(name);
    ASSERT_TRUE(law) << name;
    EXPECT_EQ(law->name(), name);
    for (double re : {0.01, 0.1, 1.0, 10.0, 100.0, 500.0})
      EXPECT_NEAR(law->correction(1.0, re), 1.0, 1e-12) << name << " Re " << re;
  }
  EXPECT_EQ(make_voidage_law("di-felice"), nullptr);
}

TEST(VoidageLaw, CrowdingRaisesTheDragMonotonically) {
  for (const std::string& name : voidage_law_names()) {
    const VoidageLawPtr law = make_voidage_law(name);
    for (double re : {0.1, 10.0, 300.0}) {
      double previous = law->correction(1.0, re);
      for (double eps = 0.98; eps >= 0.4 - 1e-12; eps -= 0.02) {
        const double f = law->correction(eps, re);
        EXPECT_GT(f, previous) << name << " eps " << eps << " Re " << re;
        previous = f;
      }
    }
  }
}

TEST(VoidageLaw, PublishedLawsBracketCarmanKozenyInStokesFlow) {
  const double eps = 0.6, phi = 0.4, carman_kozeny = 10 * phi / (eps * eps);
  for (const char* name : {"beetstra2007", "tenneti2011", "ergun-wen-yu"}) {
    const double f = make_voidage_law(name)->normalised_drag(eps, 1e-8);
    std::printf("%s: F(phi = 0.4, Re -> 0) = %.4f (Carman-Kozeny %.4f)\n", name, f, carman_kozeny);
    EXPECT_NEAR(f, carman_kozeny, 0.2 * carman_kozeny) << name;
  }
}

}  // namespace
}  // namespace shapeflow::correlations
