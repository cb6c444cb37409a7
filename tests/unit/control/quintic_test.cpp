#include <gtest/gtest.h>

#include "control/trajectory/quintic.hpp"

namespace motion::control {
namespace {

TEST(Quintic, BoundaryConditionsAndDerivativesAreConsistent) {
  QuinticTrajectory t;
  JointVector q0(2), q1(2);
  q0 << 0.0, 1.0;
  q1 << 2.0 * 3.141592653589793, -2.0;
  t.plan(q0, q1, 5.0);
  JointReference a, b, r;
  t.sample(0.0, r);
  EXPECT_NEAR((r.position - q0).norm(), 0.0, 1e-15);
  EXPECT_NEAR(r.velocity.norm() + r.acceleration.norm(), 0.0, 1e-15);
  t.sample(5.0, r);
  EXPECT_NEAR((r.position - q1).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.velocity.norm() + r.acceleration.norm(), 0.0, 1e-12);
  // Velocity and acceleration are the derivatives of position (central differences).
  const double h = 1e-5;
  for (double s = 0.1; s < 5.0; s += 0.37) {
    t.sample(s, r);
    t.sample(s + h, a);
    t.sample(s - h, b);
    EXPECT_NEAR(((a.position - b.position) / (2 * h) - r.velocity).norm(), 0.0, 1e-6);
    EXPECT_NEAR(((a.velocity - b.velocity) / (2 * h) - r.acceleration).norm(), 0.0, 1e-5);
  }
}

TEST(Quintic, MinimumDurationRespectsEveryLimit) {
  JointVector q0 = JointVector::Zero(2), q1(2), v(2), a(2), j(2);
  q1 << 1.5, -0.4;
  v << 2.0, 0.5;
  a << 5.0, 1.0;
  j << 50.0, 20.0;
  const double T = QuinticTrajectory::minimum_duration(q0, q1, v, a, j);
  QuinticTrajectory t;
  t.plan(q0, q1, T);
  JointReference r, r2;
  double peak_v[2] = {0, 0}, peak_a[2] = {0, 0}, peak_j[2] = {0, 0};
  const double dt = T / 20000.0;
  for (double s = 0.0; s <= T; s += dt) {
    t.sample(s, r);
    t.sample(s + dt, r2);
    for (int i = 0; i < 2; ++i) {
      peak_v[i] = std::max(peak_v[i], std::abs(r.velocity[i]));
      peak_a[i] = std::max(peak_a[i], std::abs(r.acceleration[i]));
      peak_j[i] = std::max(peak_j[i], std::abs(r2.acceleration[i] - r.acceleration[i]) / dt);
    }
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(peak_v[i], v[i] * (1 + 1e-9));
    EXPECT_LE(peak_a[i], a[i] * (1 + 1e-6));
    EXPECT_LE(peak_j[i], j[i] * (1 + 1e-3));
  }
  // And it is the shortest: some limit is reached (within the sampling).
  const bool tight = peak_v[0] > 0.999 * v[0] || peak_v[1] > 0.999 * v[1] || peak_a[0] > 0.999 * a[0] ||
                     peak_a[1] > 0.999 * a[1] || peak_j[0] > 0.99 * j[0] || peak_j[1] > 0.99 * j[1];
  EXPECT_TRUE(tight);
}

}  // namespace
}  // namespace motion::control
