// The decomposition into C_D, C_L, C_T, C_R (paper eqs 10 to 13, eq 13 corrected; design
// conventions): known loads give the coefficients by hand, the frame is continuous as phi goes to
// 0 and 90 degrees, a reversed axis (a line) gives the same coefficients, and a torque resisting
// a rotation has C_R > 0.
#include <gtest/gtest.h>

#include <cmath>

#include "ibm/coefficients.hpp"

namespace shapeflow::ibm {
namespace {

Vec3 axis_at(double degrees) {
  const double phi = degrees * pi / 180;
  return {std::cos(phi), 0, std::sin(phi)};
}

TEST(Coefficients, KnownLoadsByHand) {
  const Vec3 u(2, 0, 0);
  const double d = 0.5, q = 0.5 * 4;  // rho/2 |u|^2 with rho = 1
  const double area = pi * d * d / 4, volume = pi * d * d * d / 8;
  // Drag 3 along u, lift 1 away from the axis (-z for an axis leaning up), torque 0.2 about -y.
  const Coefficients c =
      translation_coefficients(Vec3(3, 0, -1), Vec3(0, -0.2, 0), u, axis_at(30), d);
  EXPECT_NEAR(c.drag, 3 / (q * area), 1e-14);
  EXPECT_NEAR(c.lift, 1 / (q * area), 1e-14);
  EXPECT_NEAR(c.pitching, 0.2 / (q * volume), 1e-14);
  EXPECT_NEAR(angle_of_attack(u, axis_at(30)), 30, 1e-12);
  EXPECT_NEAR(angle_of_attack(u, -axis_at(30)), 30, 1e-12);
}

TEST(Coefficients, FrameIsContinuousAndTheAxisIsALine) {
  const Vec3 u(1, 0, 0);
  for (const double phi : {1e-7, 45.0, 90 - 1e-7}) {
    const FlowFrame f = flow_frame(u, axis_at(phi));
    EXPECT_NEAR((f.lift - Vec3(0, 0, -1)).norm(), 0, 1e-12) << phi;
    EXPECT_NEAR((f.normal - Vec3(0, -1, 0)).norm(), 0, 1e-12) << phi;
    const FlowFrame g = flow_frame(u, -axis_at(phi));
    EXPECT_NEAR((g.lift - f.lift).norm(), 0, 1e-12) << phi;
  }
  for (const double phi : {0.0, 90.0}) {  // the fallback plane: the same frame
    const FlowFrame f = flow_frame(u, axis_at(phi));
    EXPECT_NEAR((f.lift - Vec3(0, 0, -1)).norm(), 0, 1e-12) << phi;
  }
}

// A torque about -y turns an axis at phi in the x-z plane towards larger phi: the sign of C_T.
TEST(Coefficients, PositivePitchingTorqueTurnsTheAxisBroadside) {
  const Vec3 u(1, 0, 0);
  const Vec3 a = axis_at(40);
  const FlowFrame f = flow_frame(u, a);
  const Vec3 turned = Eigen::AngleAxisd(1e-3, f.normal) * a;  // a small turn about e_n
  EXPECT_GT(angle_of_attack(u, turned), 40.0);
}

// tau_R = C_R rho/2 (d/2)^5 |Omega| Omega, resisting: Stokes's sphere, T = -8 pi mu a^3 Omega,
// gives C_R = 64 pi / Re_R with Re_R = Omega d^2 / nu (references: the Stokes limit).
TEST(Coefficients, RotationalCoefficientOfStokesSphere) {
  const double d = 1, nu = 0.5, omega = 0.2;
  const Vec3 w(0, 0, omega);
  const Vec3 torque = -8 * pi * nu * std::pow(d / 2, 3) * w;
  EXPECT_NEAR(rotational_coefficient(torque, w, d), 64 * pi / (omega * d * d / nu), 1e-12);
}

}  // namespace
}  // namespace shapeflow::ibm
