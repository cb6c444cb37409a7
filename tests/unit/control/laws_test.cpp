#include <gtest/gtest.h>

#include <cmath>

#include "chain_fixtures.hpp"
#include "control/laws/adaptive_ctc.hpp"
#include "control/laws/computed_torque.hpp"
#include "control/laws/pid.hpp"
#include "control/laws/robust_ctc.hpp"
#include "control/laws/two_link_regressor.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/plants/rigid_plant.hpp"

namespace motion::control {
namespace {

JointVector limits(double v) { return JointVector::Constant(2, v); }

CtcConfig ctc_config(double wn, double zeta) {
  CtcConfig c;
  for (auto& a : c.axis) a = {wn, zeta};
  c.torque_limit_nm = limits(1e6);
  return c;
}

TEST(ComputedTorque, GainsComeFromNaturalFrequencyAndDamping) {
  TwoLinkArm arm;
  ComputedTorqueController ctc(arm, ctc_config(12.0, 0.7));
  EXPECT_DOUBLE_EQ(ctc.kp()[0], 144.0);
  EXPECT_DOUBLE_EQ(ctc.kd()[1], 2.0 * 0.7 * 12.0);
}

TEST(ComputedTorque, UnstableGainsAreRejectedAtConfigTime) {
  TwoLinkArm arm;
  EXPECT_THROW(ComputedTorqueController(arm, ctc_config(-1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(ComputedTorqueController(arm, ctc_config(0.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(ComputedTorqueController(arm, ctc_config(10.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(ComputedTorqueController(arm, ctc_config(10.0, -0.5)), std::invalid_argument);
  EXPECT_THROW(ComputedTorqueController(arm, ctc_config(std::nan(""), 1.0)), std::invalid_argument);
  CtcConfig bad_limit = ctc_config(10.0, 1.0);
  bad_limit.torque_limit_nm[1] = 0.0;
  EXPECT_THROW(ComputedTorqueController(arm, bad_limit), std::invalid_argument);
}

TEST(ComputedTorque, ExactModelGivesTheDesignedErrorDynamics) {
  // Regulating to a fixed point from an offset: with an exact model each axis obeys
  // ë + 2ωn ė + ωn² e = 0 (ζ = 1), so e(t) = e0 (1 + ωn t) e^{−ωn t}.
  TwoLinkArm plant_model, law_model;
  RigidPlant plant(plant_model, JointFriction{});
  const double wn = 8.0;
  ComputedTorqueController ctc(law_model, ctc_config(wn, 1.0));
  JointReference ref;
  ref.resize(2);
  ref.position << 0.4, -0.3;
  JointVector e0(2);
  e0 << 0.2, -0.1;
  plant.reset(ref.position - e0, JointVector::Zero(2));
  JointState state;
  JointVector tau;
  const double dt = 1e-4;
  double worst = 0.0;
  for (int k = 1; k <= 10000; ++k) {
    state.position = plant.position();
    state.velocity = plant.velocity();
    ASSERT_EQ(ctc.update(ref, state, dt, tau), LawStatus::kOk);
    plant.step(dt, tau);
    const double t = k * dt;
    const JointVector expected = e0 * (1.0 + wn * t) * std::exp(-wn * t);
    worst = std::max(worst, (ref.position - plant.position() - expected).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 2e-3 * e0.cwiseAbs().maxCoeff());  // zero-order hold of a 10 kHz law
}

TEST(ComputedTorque, WithTheIntegralThePolesAreTheDampedPairTimesOneAtMinusWn) {
  TwoLinkArm arm;
  const double wn = 15.0, zeta = 0.8;
  CtcConfig c = ctc_config(wn, zeta);
  c.integral = true;
  ComputedTorqueController ctc(arm, c);
  // s³ + Kd s² + Kp s + Ki = (s² + 2ζωn s + ωn²)(s + ωn), coefficient by coefficient.
  EXPECT_NEAR(ctc.kd()[0], 2.0 * zeta * wn + wn, 1e-12);
  EXPECT_NEAR(ctc.kp()[0], wn * wn + 2.0 * zeta * wn * wn, 1e-9);
  EXPECT_NEAR(ctc.ki()[1], wn * wn * wn, 1e-9);
  EXPECT_EQ(ComputedTorqueController(arm, ctc_config(wn, zeta)).ki().cwiseAbs().maxCoeff(), 0.0);
}

TEST(ComputedTorque, TheIntegralTakesAnUnmodelledPayloadsGravityThatLeavesAnOffsetWithout) {
  // The plant's forearm carries 1.5 kg the law's model lacks. Without the integral the arm
  // settles where M̂ Kp e = g(q) − ĝ(q); with it, the error goes to zero.
  TwoLinkParams nominal;
  TwoLinkParams heavy = nominal;
  heavy.m2 += 1.5;
  TwoLinkArm plant_arm(heavy), law_model(nominal), truth(heavy);
  const double wn = 10.0;
  JointReference ref;
  ref.resize(2);
  ref.position << 0.3, 0.5;
  const auto settle = [&](bool integral) {
    CtcConfig c = ctc_config(wn, 1.0);
    c.integral = integral;
    ComputedTorqueController ctc(law_model, c);
    RigidPlant plant(plant_arm, JointFriction{});
    plant.reset(ref.position, JointVector::Zero(2));
    JointState state;
    JointVector tau;
    for (int k = 0; k < 20000; ++k) {  // 20 s at 1 kHz: many times 1/ωn
      state.position = plant.position();
      state.velocity = plant.velocity();
      EXPECT_EQ(ctc.update(ref, state, 1e-3, tau), LawStatus::kOk);
      plant.step(1e-3, tau);
    }
    return JointVector(plant.position());
  };
  const JointVector q_p = settle(false);
  JointMatrix m;
  JointVector g_true, g_model;
  law_model.mass_matrix(q_p, m);
  truth.gravity(q_p, g_true);
  law_model.gravity(q_p, g_model);
  const JointVector expected = m.topLeftCorner(2, 2).ldlt().solve(g_true - g_model) / (wn * wn);
  const JointVector offset = ref.position - q_p;
  EXPECT_GT(offset.norm(), 1e-3);
  EXPECT_LT((offset - expected).norm(), 1e-6 * expected.norm() + 1e-9);
  const JointVector q_i = settle(true);
  EXPECT_LT((ref.position - q_i).norm(), 1e-6 * offset.norm());
}

TEST(ComputedTorque, NonFiniteInputGivesZeroTorqueAndAStatus) {
  TwoLinkArm arm;
  ComputedTorqueController ctc(arm, ctc_config(10.0, 1.0));
  JointReference ref;
  ref.resize(2);
  JointState state;
  state.resize(2);
  state.velocity[1] = std::numeric_limits<double>::infinity();
  JointVector tau;
  EXPECT_EQ(ctc.update(ref, state, 1e-3, tau), LawStatus::kNonFinite);
  EXPECT_EQ(tau.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Regressors, ReproduceTheInverseDynamicsAtNominalParameters) {
  TwoLinkParams params;
  params.m2 = 1.3;  // a non-default arm, so parameters_of is exercised
  TwoLinkArm arm(params);
  TwoLinkRegressor full(params);
  ExtendedRegressorConfig ext_config;
  ext_config.coupling_source[1] = 0;
  ExtendedRegressor ext(arm, ext_config);
  ASSERT_EQ(ext.parameters(), 5);
  ExtendedRegressorConfig no_scale_config = ext_config;
  no_scale_config.torque_scale = false;
  ExtendedRegressor no_scale(arm, no_scale_config);
  ASSERT_EQ(no_scale.parameters(), 3);
  std::mt19937_64 rng(3);
  RegressorMatrix y;
  JointVector known;
  ParamVector pi_full, pi_ext;
  full.nominal(pi_full);
  ext.nominal(pi_ext);
  JointMatrix m, c;
  JointVector g, tau;
  for (int k = 0; k < 100; ++k) {
    const JointVector q = test::random_vector(rng, 2, 3.0);
    const JointVector qd = test::random_vector(rng, 2, 3.0);
    const JointVector v = test::random_vector(rng, 2, 3.0);
    const JointVector a = test::random_vector(rng, 2, 9.0);
    arm.mass_matrix(q, m);
    arm.coriolis_matrix(q, qd, c);
    arm.gravity(q, g);
    const JointVector expected = m * a + c * v + g;  // Slotine–Li form
    full.compute(q, qd, v, a, y, known);
    EXPECT_LT((known + y * pi_full - expected).cwiseAbs().maxCoeff(), 1e-11);
    ext.compute(q, qd, v, a, y, known);
    EXPECT_LT((known + y * pi_ext - expected).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_DOUBLE_EQ(y(1, 4), qd[0]);  // the coupling column
    no_scale.compute(q, qd, v, a, y, known);
    ParamVector zero;
    no_scale.nominal(zero);
    EXPECT_EQ(zero.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT((known - expected).cwiseAbs().maxCoeff(), 1e-11);  // the model moves to the known part
    arm.inverse_dynamics(q, qd, a, tau);
    full.compute(q, qd, qd, a, y, known);
    EXPECT_LT((known + y * pi_full - tau).cwiseAbs().maxCoeff(), 1e-11);
  }
}

AdaptiveCtcConfig adaptive_config(const Regressor& r, double gamma, double limit) {
  AdaptiveCtcConfig c;
  for (auto& a : c.axis) a = {10.0, 40.0};
  c.adaptation_gain = ParamVector::Constant(r.parameters(), gamma);
  c.torque_limit_nm = limits(limit);
  return c;
}

TEST(AdaptiveCtc, LearnsAWrongPayloadAndOutTracksComputedTorque) {
  // The law's model has the nominal forearm; the plant carries 1.5 kg more on it.
  TwoLinkParams nominal;
  TwoLinkParams heavy = nominal;
  heavy.m2 += 1.5;
  TwoLinkArm plant_arm(heavy), ctc_model(nominal);
  TwoLinkRegressor regressor(nominal);
  AdaptiveCtcConfig config = adaptive_config(regressor, 0.0, 1e6);
  config.adaptation_gain << 2.0, 0.5, 0.5, 0.5, 20.0, 20.0;
  AdaptiveCtcController adaptive(regressor, config);
  ComputedTorqueController ctc(ctc_model, ctc_config(10.0, 1.0));

  auto run = [&](Controller& law) {
    RigidPlant plant(plant_arm, JointFriction{});
    plant.reset(JointVector::Zero(2), JointVector::Zero(2));
    JointReference ref;
    ref.resize(2);
    JointState state;
    JointVector tau;
    double late_mse = 0.0;
    const double dt = 1e-3;
    for (int k = 0; k < 30000; ++k) {
      const double t = k * dt;
      ref.position << 0.5 * std::sin(t), 0.8 * std::sin(1.3 * t);
      ref.velocity << 0.5 * std::cos(t), 1.04 * std::cos(1.3 * t);
      ref.acceleration << -0.5 * std::sin(t), -1.352 * std::sin(1.3 * t);
      state.position = plant.position();
      state.velocity = plant.velocity();
      law.update(ref, state, dt, tau);
      plant.step(dt, tau);
      if (k >= 20000) late_mse += (ref.position - plant.position()).squaredNorm() / 10000.0;
    }
    return late_mse;
  };
  const double mse_ctc = run(ctc);
  const double mse_adaptive = run(adaptive);
  EXPECT_LT(mse_adaptive, 0.1 * mse_ctc);
  ParamVector truth;
  TwoLinkRegressor::parameters_of(heavy, true, truth);
  ParamVector start;
  regressor.nominal(start);
  // The gravity parameter of link 2 is excited the most; it moves toward the truth.
  EXPECT_LT(std::abs(adaptive.estimate()[5] - truth[5]), 0.5 * std::abs(start[5] - truth[5]));
}

TEST(AdaptiveCtc, EstimatesDoNotWindUpWhileTheOutputIsClipped) {
  TwoLinkArm arm;
  ExtendedRegressorConfig bias_only;
  bias_only.torque_scale = false;
  ExtendedRegressor regressor(arm, bias_only);
  AdaptiveCtcController law(regressor, adaptive_config(regressor, 5.0, 1.0));  // 1 N m: always clipped here
  JointReference ref;
  ref.resize(2);
  ref.position << 2.0, 2.0;  // far ahead: r > 0, the output sits at +limit
  JointState state;
  state.resize(2);
  JointVector tau;
  for (int k = 0; k < 1000; ++k) EXPECT_EQ(law.update(ref, state, 1e-3, tau), LawStatus::kSaturated);
  EXPECT_EQ(law.estimate().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(tau[0], 1.0);
  // The same law with room to act does adapt.
  AdaptiveCtcController roomy(regressor, adaptive_config(regressor, 5.0, 1e6));
  for (int k = 0; k < 10; ++k) roomy.update(ref, state, 1e-3, tau);
  EXPECT_GT(roomy.estimate().cwiseAbs().minCoeff(), 0.0);
}

TEST(AdaptiveCtc, BadConfigurationIsRejected) {
  TwoLinkArm arm;
  ExtendedRegressor regressor(arm, ExtendedRegressorConfig{});
  AdaptiveCtcConfig wrong_size = adaptive_config(regressor, 1.0, 10.0);
  wrong_size.adaptation_gain.resize(3);
  EXPECT_THROW(AdaptiveCtcController(regressor, wrong_size), std::invalid_argument);
  AdaptiveCtcConfig negative = adaptive_config(regressor, -1.0, 10.0);
  EXPECT_THROW(AdaptiveCtcController(regressor, negative), std::invalid_argument);
  AdaptiveCtcConfig bad_lambda = adaptive_config(regressor, 1.0, 10.0);
  bad_lambda.axis[0].lambda_rad_s = 0.0;
  EXPECT_THROW(AdaptiveCtcController(regressor, bad_lambda), std::invalid_argument);
  ExtendedRegressorConfig bad_source;
  bad_source.coupling_source[0] = 5;
  EXPECT_THROW(ExtendedRegressor(arm, bad_source), std::invalid_argument);
}

TEST(RobustCtc, BoundaryLayerMakesTheCorrectionContinuousAndBounded) {
  // With bias-only parameters Y = I, so δπ = ρ r/max(‖r‖, ε): linear inside the layer, norm ρ outside.
  // Without gravity and at rest the known model torque τ₀ is zero, leaving the correction alone.
  TwoLinkParams weightless;
  weightless.gravity = 0.0;
  TwoLinkArm arm(weightless);
  ExtendedRegressorConfig bias_only;
  bias_only.torque_scale = false;
  ExtendedRegressor regressor(arm, bias_only);
  RobustCtcConfig config;
  for (auto& a : config.axis) a = {5.0, 1e-9};
  config.rho = 3.0;
  config.epsilon = 0.1;
  config.torque_limit_nm = limits(1e6);
  RobustCtcController law(regressor, config);
  JointReference ref;
  ref.resize(2);
  JointState state;
  state.resize(2);
  JointVector tau;
  for (const double e : {1e-4, 1e-3, 0.01, 0.1, 1.0}) {
    ref.position << e, 0.0;
    law.update(ref, state, 1e-3, tau);
    const double r = 5.0 * e;
    const double expected = config.rho * r / std::max(r, config.epsilon);
    EXPECT_NEAR(tau[0], expected, 1e-6);
  }
  config.epsilon = 0.0;
  EXPECT_THROW(RobustCtcController(regressor, config), std::invalid_argument);
  config.epsilon = 0.1;
  config.rho = -1.0;
  EXPECT_THROW(RobustCtcController(regressor, config), std::invalid_argument);
}

TEST(Pid, VelocityAndAccelerationFeedforwardAddToTheOutput) {
  PidConfig config;
  config.torque_limit_nm = limits(100.0);
  config.gravity_feedforward = false;
  config.axis[0].kv = 2.0;
  config.axis[0].ka = 0.5;
  config.axis[1].kv = 1.0;
  PidController pid(2, config, nullptr);
  JointReference ref;
  ref.resize(2);
  ref.velocity << 3.0, -1.0;
  ref.acceleration << 4.0, 7.0;
  JointState state;
  state.resize(2);
  state.velocity = ref.velocity;
  JointVector tau;
  pid.update(ref, state, 1e-3, tau);
  EXPECT_DOUBLE_EQ(tau[0], 2.0 * 3.0 + 0.5 * 4.0);
  EXPECT_DOUBLE_EQ(tau[1], -1.0);
}

}  // namespace
}  // namespace motion::control
