// The kernels' defining properties (Roma et al. 1999; Peskin 2002, sec. 6): even, zero outside
// the support, largest at zero and decreasing, unit mass and zero first moment for every shift of
// the grid (to rounding), and for Peskin's kernel the sum of squares 3/8. The hat is exactly
// linear interpolation: its weights are 1 - s and s at a shift s.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "ibm/kernels/delta_kernel.hpp"

namespace shapeflow::ibm {
namespace {

TEST(DeltaKernels, UnitMassZeroFirstMomentAtEveryShift) {
  for (const auto& name : delta_kernel_names()) {
    const auto phi = make_delta_kernel(name);
    for (double shift = 0; shift < 1; shift += 0.01) {
      double mass = 0, moment = 0, squares = 0;
      for (int j = -4; j <= 4; ++j) {
        const double r = shift - j;
        mass += (*phi)(r);
        moment += r * (*phi)(r);
        squares += (*phi)(r) * (*phi)(r);
      }
      EXPECT_NEAR(mass, 1.0, 1e-14) << name << " shift " << shift;
      EXPECT_NEAR(moment, 0.0, 1e-14) << name << " shift " << shift;
      if (name == "peskin4") {
        EXPECT_NEAR(squares, 3.0 / 8.0, 1e-14) << shift;
      }
      if (name == "hat2") {
        EXPECT_NEAR((*phi)(shift), 1 - shift, 1e-15);
        EXPECT_NEAR((*phi)(shift - 1), shift, 1e-15);
      }
    }
  }
}

TEST(DeltaKernels, EvenCompactAndPeakedAtZero) {
  for (const auto& name : delta_kernel_names()) {
    const auto phi = make_delta_kernel(name);
    EXPECT_EQ((*phi)(phi->support()), 0.0) << name;
    EXPECT_EQ((*phi)(phi->support() + 0.3), 0.0) << name;
    double previous = (*phi)(0);
    for (double r = 0.01; r < phi->support(); r += 0.01) {
      EXPECT_DOUBLE_EQ((*phi)(r), (*phi)(-r)) << name;
      EXPECT_LE((*phi)(r), previous + 1e-15) << name << " r " << r;
      EXPECT_GE((*phi)(r), 0.0) << name;
      previous = (*phi)(r);
    }
  }
  EXPECT_THROW(make_delta_kernel("roma"), InputError);
}

}  // namespace
}  // namespace shapeflow::ibm
