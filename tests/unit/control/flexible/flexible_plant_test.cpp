// The elastic plant: energy conservation without input, and convergence to the rigid arm
// (rotors included) as the joints stiffen, on the same torque input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "control/flexible/flexible_plant.hpp"
#include "control/models/two_link_arm.hpp"
#include "control/plants/rigid_plant.hpp"

namespace motion::control {
namespace {

/// Highest natural frequency of the arm linearised at q: the generalised eigenproblem of
/// M = diag(B(q), J) and the spring coupling [K −K; −K K] (rad/s).
double fastest_mode_rad_s(const ElasticArm& arm, const Vec2& q) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero(), kk = Eigen::Matrix4d::Zero();
  m.topLeftCorner<2, 2>() = arm.inertia(q);
  m.bottomRightCorner<2, 2>() = arm.rotor_inertia();
  const Mat2& k = arm.stiffness();
  kk << k, -k, -k, k;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix4d> modes(kk, m, Eigen::EigenvaluesOnly);
  return std::sqrt(modes.eigenvalues().maxCoeff());
}

/// Two draws in a defined order (a constructor's arguments have none).
Vec2 draw(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  const double a = u(rng);
  return {a, u(rng)};
}

TEST(FlexibleTwoLinkPlant, ConservesEnergyWithinRk4sBoundWithoutInputOrDamping) {
  for (double k : {200.0, 1000.0, 10000.0}) {
    ElasticArmParams p;
    p.k1 = p.k2 = k;
    const double h = 1e-4;  // the plant's RK4 substep
    FlexibleTwoLinkPlant plant(p, h);
    std::mt19937 rng(3);
    const Vec2 q0 = draw(rng, 1.0), qd0 = draw(rng, 2.0);
    const Vec2 theta0 = q0 + draw(rng, 0.05), theta_d0 = draw(rng, 2.0);
    plant.set_state(q0, qd0, theta0, theta_d0);
    const double e0 = plant.energy();
    JointVector zero = JointVector::Zero(2);
    const int calls = 3000;  // 3 s in 1 ms calls
    double worst = 0.0;
    for (int i = 0; i < calls; ++i) {
      plant.step(1e-3, zero);
      worst = std::max(worst, std::abs(plant.energy() - e0));
    }
    // On an oscillator of frequency ω, one RK4 step of h multiplies the energy by
    // |R(iωh)|² = 1 − (ωh)⁶/72 + (ωh)⁸/576. The bound lets every joule drift at the rate of the
    // fastest linearised mode, with a factor 3 for the nonlinear coupling and the mode's change
    // with the configuration. The energy scale is the kinetic plus spring energy (what the
    // modes carry) plus |e0| (gravity's part, and its sign).
    const ElasticArm& arm = plant.model();
    const Vec2 deflection = theta0 - q0;
    const double carried = 0.5 * qd0.dot(arm.inertia(q0) * qd0) + 0.5 * theta_d0.dot(arm.rotor_inertia() * theta_d0) +
                           0.5 * deflection.dot(arm.stiffness() * deflection);
    const double theta = fastest_mode_rad_s(arm, q0) * h;
    const double steps = calls * 1e-3 / h;
    const double bound = 3.0 * steps * std::pow(theta, 6) / 72.0 * (carried + std::abs(e0));
    EXPECT_LT(worst, bound) << "K = " << k;
    // And the integrator really is that good: the bound is well below the energy itself.
    EXPECT_LT(bound, 1e-3 * (carried + std::abs(e0))) << "K = " << k;
  }
}

TEST(FlexibleTwoLinkPlant, EncoderViewIsTheMotorSideAndResetHangsTheLinkInItsSprings) {
  ElasticArmParams p;
  p.k1 = p.k2 = 500.0;
  FlexibleTwoLinkPlant plant(p);
  JointVector theta(2), zero = JointVector::Zero(2);
  theta << 0.3, -0.4;
  plant.reset(theta, zero);
  EXPECT_DOUBLE_EQ(plant.position()[0], 0.3);
  EXPECT_DOUBLE_EQ(plant.position()[1], -0.4);
  // At the static equilibrium the link feels no net torque: it stays put when the motor is held
  // with the elastic torque it carries.
  const Vec2 tau_el = plant.elastic_torque();
  const Vec2 g = plant.model().gravity(plant.link_position());
  EXPECT_NEAR((tau_el - g).norm(), 0.0, 1e-10);
  JointVector hold(2);
  hold << tau_el[0], tau_el[1];
  const Vec2 q_before = plant.link_position();
  for (int i = 0; i < 100; ++i) plant.step(1e-3, hold);
  EXPECT_NEAR((plant.link_position() - q_before).norm(), 0.0, 1e-9);
}

double deviation_from_rigid(double k) {
  const TwoLinkParams arm_params;
  ElasticArmParams p;
  p.arm = arm_params;
  p.k1 = p.k2 = k;
  FlexibleTwoLinkPlant elastic(p);
  TwoLinkArm rigid_model(arm_params, true);
  RigidPlant rigid(rigid_model, JointFriction{});
  const Vec2 q0(0.2, -0.3);
  elastic.reset_link(q0, Vec2::Zero());
  JointVector q(2), zero = JointVector::Zero(2);
  q << q0[0], q0[1];
  rigid.reset(q, zero);
  const Vec2 g0 = elastic.model().gravity(q0);
  double worst = 0.0;
  JointVector tau(2);
  for (int i = 0; i < 1000; ++i) {
    const double t = 1e-3 * i;
    tau << g0[0] + 8.0 * std::sin(2.0 * t), g0[1] + 0.4 * std::sin(3.0 * t);
    elastic.step(1e-3, tau);
    for (int s = 0; s < 10; ++s) rigid.step(1e-4, tau);
    const Vec2 diff = elastic.link_position() - Vec2(rigid.position()[0], rigid.position()[1]);
    worst = std::max(worst, diff.cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(FlexibleTwoLinkPlant, ConvergesToTheRigidArmAsStiffnessGrows) {
  // The deflection that carries a torque τ is τ / K, so the link's deviation from the rigid arm
  // must shrink about tenfold per decade of stiffness and vanish in the limit.
  const double d3 = deviation_from_rigid(1e3);
  const double d4 = deviation_from_rigid(1e4);
  const double d5 = deviation_from_rigid(1e5);
  const double d6 = deviation_from_rigid(1e6);
  EXPECT_LT(d4, 0.3 * d3);
  EXPECT_LT(d5, 0.3 * d4);
  EXPECT_LT(d6, 0.3 * d5);
  // Bound at K = 10⁶: a torque of ~50 N m deflects by 5e-5 rad.
  EXPECT_LT(d6, 1e-4);
}

}  // namespace
}  // namespace motion::control
