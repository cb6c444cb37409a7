// The standard robot controller: its command delay and interpolation exactly, its static gain
// of one under gravity, and the first-order lag its position gain sets.
#include <gtest/gtest.h>

#include <cmath>

#include "control/compliant/compliant_robot.hpp"
#include "control/compliant/compliant_scenario.hpp"

namespace motion::control {
namespace {

ServoParams servo_params() { return default_scenario().robot.servo; }

TEST(StandardServo, CommandsWaitTheirDelayThenInterpolateLinearly) {
  ServoParams p = servo_params();
  p.velocity_bandwidth_rad_s = 1.0;  // the force only shows the reference: r − q with q held at 0
  p.velocity_integral_rad_s = 0.0;
  p.velocity_filter_s = 0.0;
  p.axis_mass_kg = JointVector::Constant(1, 64.0);
  p.force_limit_n = JointVector::Constant(1, 3000.0);
  StandardServo servo(1, p);
  JointVector zero = JointVector::Zero(1);
  servo.reset(zero, zero);
  JointVector step(1);
  step << 1e-3;
  const double gain = p.axis_mass_kg[0] * p.velocity_bandwidth_rad_s * p.position_gain_1_s;
  for (int cycle = 0; cycle < p.delay_cycles + 2; ++cycle) {
    servo.command(step);  // the same step every cycle from cycle 0 on
    for (int tick = 0; tick < p.ticks_per_interface; ++tick) {
      const double reference = servo.update(tick, zero)[0] / gain;
      double expected = 0.0;
      if (cycle == p.delay_cycles) expected = 1e-3 * (tick + 1) / p.ticks_per_interface;
      if (cycle > p.delay_cycles) expected = 1e-3;
      EXPECT_NEAR(reference, expected, 1e-15) << "cycle " << cycle << " tick " << tick;
    }
  }
}

TEST(StandardServo, HoldsAnOffsetCommandExactlyAgainstGravity) {
  CompliantScenario s = default_scenario();
  s.robot.sensor.noise_m = 0.0;
  CompliantRobot robot(s.robot);
  robot.reset(s.start_flange_m, 1);
  const Vec3 goal = s.start_flange_m + Vec3(2e-3, -1e-3, 3e-3);
  for (int k = 0; k < 1500; ++k) robot.cycle(goal);
  // Integral action: no steady error beyond an encoder count (and the interface's rounding).
  const Vec3 arm = robot.read().arm_m - robot.tcp_offset();
  EXPECT_LT((arm - goal).cwiseAbs().maxCoeff(), 2.0 * s.robot.servo.encoder_resolution_m);
}

TEST(StandardServo, LagsLikeItsPositionGainAfterTheDelay) {
  // With the velocity loop much faster than K_v the position loop is first order: after the
  // delay and half an interpolation cycle, 1 − 1/e of a step is reached in 1/K_v. The inner loop
  // (ω_v = 8 K_v) adds about 1/ω_v; allow a quarter of 1/K_v.
  CompliantScenario s = default_scenario();
  CompliantRobot robot(s.robot);
  robot.reset(s.start_flange_m, 1);
  const double dx = 1e-3;
  const Vec3 goal = s.start_flange_m + Vec3(dx, 0.0, 0.0);
  const double t = robot.period_s();
  double rise = -1.0;
  double previous = 0.0;
  for (int k = 1; k < 200 && rise < 0.0; ++k) {
    robot.cycle(goal);
    const double x = robot.read().arm_m.x() - robot.tcp_offset().x() - s.start_flange_m.x();
    if (x >= (1.0 - std::exp(-1.0)) * dx) rise = t * (k - 1 + ((1.0 - std::exp(-1.0)) * dx - previous) / (x - previous));
    previous = x;
  }
  const double dead = t * (s.robot.servo.delay_cycles + 0.5);
  const double tau = 1.0 / s.robot.servo.position_gain_1_s;
  ASSERT_GT(rise, 0.0);
  EXPECT_NEAR(rise - dead, tau, 0.25 * tau);
}

}  // namespace
}  // namespace motion::control
