// Rotation integrators: unit quaternions without renormalisation, conservation in torque-free
// motion, the intermediate-axis flip against the exact (Jacobi elliptic) solution, and the order of
// convergence under a prescribed torque.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/rotation/rotation_integrator.hpp"

namespace shapeflow::dem {
namespace {

const Vec3 inertia(1.0, 2.0, 3.0);  // an asymmetric body, I1 < I2 < I3

struct Trajectory {
  RotationState state;
  Vec3 omega;  // synchronised to the final time
};

Trajectory integrate(const RotationIntegrator& scheme, Vec3 omega0, const Vec3& torque, double dt,
                     long steps) {
  RotationState s;
  s.omega_body = omega0;
  s.omega_body = scheme.initial_omega(s, inertia, torque, dt);
  for (long n = 0; n < steps; ++n) scheme.advance(s, inertia, torque, dt);
  return {s, scheme.omega_now(s, inertia, torque, dt)};
}

double kinetic_energy(const Vec3& w) {
  return 0.5 * w.dot(inertia.cwiseProduct(w));
}
Vec3 angular_momentum_world(const Quat& q, const Vec3& w) {
  return q * inertia.cwiseProduct(w);
}

TEST(RotationIntegrators, SmallAngleSeriesIsTheClosedFormToRounding) {
  // The quaternion [cos x, sin x w/|w|] with x = |w| h, by its definition, on both sides of the
  // switch to the Taylor series at x = 1e-2 and at the angles of real steps (1e-8 to 1e-3).
  const Vec3 direction = Vec3(0.3, -2.0, 0.7).normalized();
  for (double x : {0.0, 1e-8, 1e-5, 1e-3, 5e-3, 0.99e-2, 1.01e-2, 0.1, 1.0}) {
    const double h = 2.5e-6, magnitude = x / h;
    const Quat q = rotation_quaternion(magnitude * direction, h);
    const Vec3 axis = std::sin(x) * direction;
    EXPECT_NEAR(q.w(), std::cos(x), 2e-16) << "x = " << x;
    EXPECT_NEAR((q.vec() - axis).norm(), 0.0, 2e-16 * std::max(1.0, x / 1e-2)) << "x = " << x;
    EXPECT_NEAR(q.norm(), 1.0, 3e-16) << "x = " << x;
  }
}

TEST(RotationIntegrators, QuaternionStaysUnitOverAMillionSteps) {
  for (const auto& name : rotation_integrator_names()) {
    const auto scheme = make_rotation_integrator(name);
    const Vec3 w0(0.3, 2.0, -0.7);
    const Trajectory r = integrate(*scheme, w0, Vec3::Zero(), 1e-3, 1'000'000);
    // No renormalisation: products of unit quaternions keep |q| = 1 to accumulated rounding,
    // about sqrt(steps) * 1e-16.
    EXPECT_NEAR(r.state.orientation.norm(), 1.0, 1e-12) << name;
    const Vec3 l0 = angular_momentum_world(Quat::Identity(), w0);
    std::printf(
        "%s: over 1e6 steps (dt = 1e-3, |w| dt = 2.1e-3): | |q| - 1 | = %.2g, energy drift "
        "%.3g, angular momentum drift %.3g\n",
        name.c_str(), std::abs(r.state.orientation.norm() - 1.0),
        (kinetic_energy(r.omega) - kinetic_energy(w0)) / kinetic_energy(w0),
        (angular_momentum_world(r.state.orientation, r.omega) - l0).norm() / l0.norm());
  }
}

TEST(RotationIntegrators, TorqueFreeMotionConservesEnergyAndAngularMomentum) {
  // Errors of a second order scheme fall fourfold when dt halves; both must be small at dt = 1e-3
  // (|w| dt ~ 2e-3).
  for (const auto& name : rotation_integrator_names()) {
    const auto scheme = make_rotation_integrator(name);
    const Vec3 w0(0.3, 2.0, -0.7);
    const double e0 = kinetic_energy(w0);
    const Vec3 l0 = angular_momentum_world(Quat::Identity(), w0);
    std::vector<double> energy_error, momentum_error;
    for (double dt : {2e-3, 1e-3}) {
      const Trajectory r = integrate(*scheme, w0, Vec3::Zero(), dt, long(20.0 / dt));
      energy_error.push_back(std::abs(kinetic_energy(r.omega) - e0) / e0);
      momentum_error.push_back((angular_momentum_world(r.state.orientation, r.omega) - l0).norm() /
                               l0.norm());
    }
    EXPECT_LT(energy_error[1], 1e-4) << name;
    EXPECT_LT(momentum_error[1], 1e-3) << name;
    std::printf("%s: after t = 20, energy error %.3g, angular momentum error %.3g (dt = 1e-3)\n",
                name.c_str(), energy_error[1], momentum_error[1]);
  }
}

// Period of the torque-free motion of an asymmetric top (Landau & Lifshitz, Mechanics, sec. 37):
// for M^2 > 2 E I2, w2 = A sn(lambda t, k) with lambda = sqrt((I3 - I2)(M^2 - 2 E I1) / (I1 I2 I3))
// and k^2 = (I2 - I1)(2 E I3 - M^2) / ((I3 - I2)(M^2 - 2 E I1)); w2 changes sign every
// 2K(k)/lambda.
double exact_flip_interval(const Vec3& w) {
  const double e = kinetic_energy(w), m2 = inertia.cwiseProduct(w).squaredNorm();
  const double i1 = inertia(0), i2 = inertia(1), i3 = inertia(2);
  EXPECT_GT(m2, 2 * e * i2);
  const double lambda = std::sqrt((i3 - i2) * (m2 - 2 * e * i1) / (i1 * i2 * i3));
  const double k = std::sqrt((i2 - i1) * (2 * e * i3 - m2) / ((i3 - i2) * (m2 - 2 * e * i1)));
  return 2.0 * std::comp_ellint_1(k) / lambda;
}

TEST(RotationIntegrators, IntermediateAxisFlipPeriodMatchesJacobiSolution) {
  const Vec3 w0(0.1, 1.0, 0.1);  // spinning close to the unstable intermediate axis
  const double exact = exact_flip_interval(w0);
  for (const auto& name : rotation_integrator_names()) {
    const auto scheme = make_rotation_integrator(name);
    const double dt = 1e-3;
    RotationState s;
    s.omega_body = scheme->initial_omega({Quat::Identity(), w0}, inertia, Vec3::Zero(), dt);
    std::vector<double> crossings;
    double previous = w0.y(), t = 0;
    while (crossings.size() < 7 && t < 2000) {
      scheme->advance(s, inertia, Vec3::Zero(), dt);
      t += dt;
      const double now = scheme->omega_now(s, inertia, Vec3::Zero(), dt).y();
      if ((now < 0) != (previous < 0)) crossings.push_back(t - dt * now / (now - previous));
      previous = now;
    }
    ASSERT_EQ(crossings.size(), 7u) << name;
    const double measured = (crossings.back() - crossings.front()) / 6.0;
    EXPECT_NEAR(measured, exact, 0.01 * exact) << name;  // issue 3: within 1%
    std::printf("%s: flip interval %.6f, exact %.6f\n", name.c_str(), measured, exact);
  }
}

// A reference solution of the continuous equations by classical RK4 at a tiny step:
// dq/dt = 1/2 (0, w_world) q, I dw/dt = t_b - w x I w.
RotationState reference(const Vec3& w0, const Vec3& torque, double t_end) {
  struct Y {
    Eigen::Vector4d q;
    Vec3 w;
  };
  auto derivative = [&](const Y& y) {
    const Quat q(y.q(0), y.q(1), y.q(2), y.q(3));
    const Quat qn = q.normalized();
    const Vec3 w_world = qn * y.w;
    const Quat dq = Quat(0, w_world.x(), w_world.y(), w_world.z()) * q;
    return Y{0.5 * Eigen::Vector4d(dq.w(), dq.x(), dq.y(), dq.z()),
             angular_acceleration(inertia, y.w, qn.conjugate() * torque)};
  };
  auto axpy = [](const Y& a, double h, const Y& b) { return Y{a.q + h * b.q, a.w + h * b.w}; };
  Y y{Eigen::Vector4d(1, 0, 0, 0), w0};
  const int steps = 200000;
  const double h = t_end / steps;
  for (int n = 0; n < steps; ++n) {
    const Y k1 = derivative(y), k2 = derivative(axpy(y, h / 2, k1)),
            k3 = derivative(axpy(y, h / 2, k2)), k4 = derivative(axpy(y, h, k3));
    y.q += h / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
    y.w += h / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w);
  }
  return {Quat(y.q(0), y.q(1), y.q(2), y.q(3)).normalized(), y.w};
}

TEST(RotationIntegrators, OrderOfConvergenceUnderAPrescribedTorque) {
  const Vec3 w0(0.5, -0.3, 0.8), torque(0.3, -0.2, 0.5);
  const double t_end = 2.0;
  const RotationState exact = reference(w0, torque, t_end);
  for (const auto& name : rotation_integrator_names()) {
    const auto scheme = make_rotation_integrator(name);
    std::vector<double> w_error, q_error;
    for (double dt : {0.02, 0.01, 0.005}) {
      const Trajectory r = integrate(*scheme, w0, torque, dt, std::lround(t_end / dt));
      w_error.push_back((r.omega - exact.omega_body).norm());
      q_error.push_back(r.state.orientation.angularDistance(exact.orientation));
    }
    const double w_order = std::log2(w_error[1] / w_error[2]);
    const double q_order = std::log2(q_error[1] / q_error[2]);
    std::printf("%s: observed order %.2f (angular velocity), %.2f (orientation)\n", name.c_str(),
                w_order, q_order);
    // Both schemes are second order (Zhao & van Wachem 2013; Seelen et al. 2016).
    EXPECT_NEAR(w_order, 2.0, 0.2) << name;
    EXPECT_NEAR(q_order, 2.0, 0.2) << name;
  }
}

}  // namespace
}  // namespace shapeflow::dem
