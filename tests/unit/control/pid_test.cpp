// PID anti-windup on a unit inertia: with the output saturated the integrator must stop
// growing, and the recovery after saturation must overshoot less than plain integration.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "control/laws/pid.hpp"

namespace motion::control {
namespace {

struct StepResult {
  double overshoot = 0.0;
  double integral_at_saturation_end = 0.0;
  double max_abs_integral = 0.0;
};

/// A 1-DoF inertia J q̈ = τ, stepped to a target far enough to saturate the torque.
StepResult run_step(AntiWindup rule) {
  PidConfig cfg;
  cfg.axis[0] = {400.0, 1000.0, 40.0, 0.0};
  cfg.torque_limit_nm.setConstant(1, 30.0);
  cfg.anti_windup = rule;
  cfg.gravity_feedforward = false;
  PidController pid(1, cfg, nullptr);
  JointReference ref;
  ref.resize(1);
  ref.position[0] = 1.0;
  JointState s;
  s.resize(1);
  JointVector tau(1);
  const double j = 1.0, dt = 1e-3;
  StepResult r;
  bool saturated_before = false;
  for (int k = 0; k < 6000; ++k) {
    const LawStatus status = pid.update(ref, s, dt, tau);
    const bool sat = status == LawStatus::kSaturated;
    if (saturated_before && !sat && r.integral_at_saturation_end == 0.0) r.integral_at_saturation_end = pid.integral()[0];
    saturated_before = saturated_before || sat;
    r.max_abs_integral = std::max(r.max_abs_integral, std::abs(pid.integral()[0]));
    s.velocity[0] += tau[0] / j * dt;
    s.position[0] += s.velocity[0] * dt;
    r.overshoot = std::max(r.overshoot, s.position[0] - 1.0);
  }
  EXPECT_NEAR(s.position[0], 1.0, 1e-3) << "settles on the target";
  return r;
}

TEST(PidAntiWindup, OutputNeverExceedsTheLimit) {
  PidConfig cfg;
  cfg.axis[0] = {1e4, 1e4, 10.0, 0.0};
  cfg.torque_limit_nm.setConstant(1, 5.0);
  PidController pid(1, cfg, nullptr);
  JointReference ref;
  ref.resize(1);
  JointState s;
  s.resize(1);
  JointVector tau(1);
  for (double e : {-10.0, -0.1, 0.0, 0.3, 100.0}) {
    ref.position[0] = e;
    pid.update(ref, s, 1e-3, tau);
    EXPECT_LE(std::abs(tau[0]), 5.0);
  }
}

TEST(PidAntiWindup, IntegratorStopsGrowingWhileSaturated) {
  for (AntiWindup rule : {AntiWindup::kConditional, AntiWindup::kBackCalculation}) {
    PidConfig cfg;
    cfg.axis[0] = {400.0, 2000.0, 40.0, 0.0};
    cfg.torque_limit_nm.setConstant(1, 20.0);
    cfg.anti_windup = rule;
    cfg.gravity_feedforward = false;
    PidController pid(1, cfg, nullptr);
    JointReference ref;
    ref.resize(1);
    ref.position[0] = 1.0;
    JointState blocked;  // a blocked axis: the error never shrinks, the output stays saturated
    blocked.resize(1);
    JointVector tau(1);
    for (int k = 0; k < 500; ++k) pid.update(ref, blocked, 1e-3, tau);
    for (int k = 0; k < 4000; ++k) pid.update(ref, blocked, 1e-3, tau);
    const double after_four_seconds = pid.integral()[0];
    for (int k = 0; k < 1000; ++k) pid.update(ref, blocked, 1e-3, tau);
    const double after_five_seconds = pid.integral()[0];
    // Plain integration adds ki·e = 2000 N m every second, forever; with anti-windup the state
    // has settled: the last second adds almost nothing.
    const double plain_growth_per_second = cfg.axis[0].ki * ref.position[0];
    EXPECT_LT(std::abs(after_five_seconds - after_four_seconds), 1e-3 * plain_growth_per_second)
        << static_cast<int>(rule);
    EXPECT_LT(std::abs(after_five_seconds), 0.1 * 5.0 * plain_growth_per_second) << static_cast<int>(rule);
  }
}

TEST(PidAntiWindup, RecoveryOvershootsLessThanWithout) {
  const StepResult plain = run_step(AntiWindup::kNone);
  const StepResult conditional = run_step(AntiWindup::kConditional);
  const StepResult back = run_step(AntiWindup::kBackCalculation);
  EXPECT_GT(plain.overshoot, 0.0);
  EXPECT_LT(conditional.overshoot, plain.overshoot);
  EXPECT_LT(back.overshoot, plain.overshoot);
  EXPECT_LT(conditional.max_abs_integral, plain.max_abs_integral);
  EXPECT_LT(back.max_abs_integral, plain.max_abs_integral);
}

TEST(Pid, NonFiniteInputZeroesTheOutput) {
  PidConfig cfg;
  cfg.axis[0] = {10.0, 1.0, 1.0, 0.0};
  cfg.torque_limit_nm.setConstant(1, 5.0);
  PidController pid(1, cfg, nullptr);
  JointReference ref;
  ref.resize(1);
  ref.position[0] = std::numeric_limits<double>::quiet_NaN();
  JointState s;
  s.resize(1);
  JointVector tau(1);
  EXPECT_EQ(pid.update(ref, s, 1e-3, tau), LawStatus::kNonFinite);
  EXPECT_EQ(tau[0], 0.0);
}

PidConfig valid_two_axis_config() {
  PidConfig cfg;
  cfg.axis[0] = {100.0, 10.0, 5.0, 0.0};
  cfg.axis[1] = {50.0, 0.0, 2.0, 0.0};
  cfg.torque_limit_nm.setConstant(2, 20.0);
  return cfg;
}

TEST(PidGains, TheConstructorRefusesWhatTheOtherLawsRefuse) {
  EXPECT_NO_THROW(PidController(2, valid_two_axis_config(), nullptr));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto refused = [](const PidConfig& cfg, const char* why) {
    try {
      PidController pid(2, cfg, nullptr);
      ADD_FAILURE() << "accepted: " << why;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("pid: axis"), std::string::npos) << why << ": " << e.what();
    }
  };
  PidConfig c = valid_two_axis_config();
  c.axis[1].kp = -1.0;
  refused(c, "negative kp");
  c = valid_two_axis_config();
  c.axis[0].kd = nan;
  refused(c, "NaN kd");
  c = valid_two_axis_config();
  c.axis[0].ki = std::numeric_limits<double>::infinity();
  refused(c, "infinite ki");
  c = valid_two_axis_config();
  c.torque_limit_nm[1] = 0.0;
  refused(c, "zero torque limit");
  c = valid_two_axis_config();
  c.torque_limit_nm.setConstant(1, 20.0);
  EXPECT_THROW(PidController(2, c, nullptr), std::invalid_argument) << "one limit for two axes";
  EXPECT_THROW(PidController(0, valid_two_axis_config(), nullptr), std::invalid_argument);
}

TEST(PidGains, SetGainsKeepsTheRunningGainsWhenTheNewOnesWouldBeRefused) {
  PidController pid(2, valid_two_axis_config(), nullptr);
  PidConfig bad = valid_two_axis_config();
  bad.axis[0].kp = -5.0;
  EXPECT_FALSE(pid.set_gains(bad));
  EXPECT_EQ(pid.config().axis[0].kp, 100.0);
  PidConfig good = valid_two_axis_config();
  good.axis[0].kp = 200.0;
  EXPECT_TRUE(pid.set_gains(good));
  EXPECT_EQ(pid.config().axis[0].kp, 200.0);
}

}  // namespace
}  // namespace motion::control
