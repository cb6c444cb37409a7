// The elastic plant: energy conservation without input, and convergence to the rigid arm
// (rotors included) as the joints stiffen, on the same torque input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/flexible/flexible_plant.hpp"
#include "control/models/two_link_arm.hpp"
#include "control/plants/rigid_plant.hpp"

namespace motion::control {
namespace {

TEST(FlexibleTwoLinkPlant, ConservesEnergyWithoutInputOrDamping) {
  for (double k : {200.0, 1000.0, 10000.0}) {
    ElasticArmParams p;
    p.k1 = p.k2 = k;
    FlexibleTwoLinkPlant plant(p);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vec2 q0(u(rng), u(rng));
    plant.set_state(q0, Vec2(2.0 * u(rng), 2.0 * u(rng)), q0 + Vec2(0.05 * u(rng), 0.05 * u(rng)),
                    Vec2(2.0 * u(rng), 2.0 * u(rng)));
    const double e0 = plant.energy();
    JointVector zero = JointVector::Zero(2);
    double worst = 0.0;
    for (int i = 0; i < 3000; ++i) {  // 3 s in 1 ms calls, 10 RK4 substeps each
      plant.step(1e-3, zero);
      worst = std::max(worst, std::abs(plant.energy() - e0));
    }
    // RK4's energy error is O(h⁴); with h = 0.1 ms it must stay far below a micro-joule per joule.
    EXPECT_LT(worst, 1e-6 * std::max(1.0, std::abs(e0))) << "K = " << k;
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
