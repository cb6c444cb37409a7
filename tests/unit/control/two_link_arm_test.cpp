// The closed-form 2-link arm: structural properties of the manipulator equation, checked on
// random states, and energy conservation of the simulated plant.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>

#include "control/models/two_link_arm.hpp"
#include "control/plants/rigid_plant.hpp"

namespace motion::control {
namespace {

JointVector random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  JointVector v(2);
  v << d(rng), d(rng);
  return v;
}

TEST(TwoLinkArm, MassMatrixIsSymmetricPositiveDefinite) {
  TwoLinkArm arm;
  std::mt19937 rng(7);
  JointMatrix m;
  for (int trial = 0; trial < 1000; ++trial) {
    arm.mass_matrix(random_vector(rng, 3.2), m);
    EXPECT_DOUBLE_EQ(m(0, 1), m(1, 0));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m.topLeftCorner<2, 2>());
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(TwoLinkArm, MdotMinusTwoCIsSkewSymmetric) {
  TwoLinkArm arm;
  std::mt19937 rng(11);
  JointMatrix m_plus, m_minus, c;
  const double h = 1e-6;
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q = random_vector(rng, 3.2);
    const JointVector qd = random_vector(rng, 4.0);
    const JointVector x = random_vector(rng, 1.0);
    // Ṁ along the motion, by central differences of M(q ± h q̇).
    arm.mass_matrix(q + h * qd, m_plus);
    arm.mass_matrix(q - h * qd, m_minus);
    const JointMatrix m_dot = (m_plus - m_minus) / (2.0 * h);
    arm.coriolis_matrix(q, qd, c);
    const double form = x.dot((m_dot - 2.0 * c) * x);
    EXPECT_NEAR(form, 0.0, 1e-7) << "trial " << trial;
  }
}

TEST(TwoLinkArm, InverseDynamicsMatchesMatrixForm) {
  TwoLinkArm arm;
  std::mt19937 rng(3);
  JointMatrix m, c;
  JointVector g, tau;
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = random_vector(rng, 3.2), qd = random_vector(rng, 4.0), qdd = random_vector(rng, 10.0);
    arm.mass_matrix(q, m);
    arm.coriolis_matrix(q, qd, c);
    arm.gravity(q, g);
    arm.inverse_dynamics(q, qd, qdd, tau);
    const JointVector expected = m * qdd + c * qd + g;
    EXPECT_NEAR((tau - expected).norm(), 0.0, 1e-12);
  }
}

TEST(TwoLinkArm, GravityIsTheGradientOfPotentialEnergy) {
  TwoLinkArm arm;
  std::mt19937 rng(5);
  JointVector g;
  const JointVector zero = JointVector::Zero(2);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = random_vector(rng, 3.2);
    arm.gravity(q, g);
    for (int i = 0; i < 2; ++i) {
      JointVector dq = JointVector::Zero(2);
      dq[i] = 1e-6;
      const double grad = (arm.energy(q + dq, zero) - arm.energy(q - dq, zero)) / 2e-6;
      EXPECT_NEAR(g[i], grad, 1e-6);
    }
  }
}

TEST(RigidPlant, ConservesEnergyInFreeMotionWithoutFriction) {
  TwoLinkArm arm;
  RigidPlant plant(arm, JointFriction{});
  JointVector q(2), qd(2);
  q << 0.3, -0.8;
  qd << 1.5, -2.0;
  plant.reset(q, qd);
  const double e0 = plant.energy();
  const JointVector tau = JointVector::Zero(2);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {  // 2 s at 10 kHz RK4
    plant.step(1e-4, tau);
    worst = std::max(worst, std::abs(plant.energy() - e0));
  }
  // Relative drift of RK4 at this step is O(h^4); the swing moves several joules around.
  EXPECT_LT(worst / std::abs(e0), 1e-7);
}

TEST(RigidPlant, FrictionOnlyDissipates) {
  TwoLinkArm arm;
  JointFriction friction;
  friction.joint[0] = {1.0, 1.2, 0.05, 0.5, 0.01};
  friction.joint[1] = {0.3, 0.4, 0.05, 0.1, 0.01};
  RigidPlant plant(arm, friction);
  JointVector q(2), qd(2);
  q << 0.0, 0.5;
  qd << 2.0, -1.0;
  plant.reset(q, qd);
  double previous = plant.energy();
  const JointVector tau = JointVector::Zero(2);
  for (int k = 0; k < 20000; ++k) {
    plant.step(1e-4, tau);
    const double e = plant.energy();
    EXPECT_LE(e, previous + 1e-9) << "step " << k;
    previous = e;
  }
}

}  // namespace
}  // namespace motion::control
