// The compliant cell's group law: its preview inside the cycle (one end-effector and one robot
// filter output per cycle from preallocated windows) against the offline filters applied to
// the whole path (PreviewFilter::apply), its delay, a force target switching an axis to the
// force law bumplessly, and the hand-back at the approach speed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/compliant/compliant_force_law.hpp"
#include "control/compliant/compliant_scenario.hpp"
#include "control/compliant/force_experiment.hpp"

namespace motion::control {
namespace {

/// A filter of `past` and `future` random 3×3 gains (seeded): any filter of eq. 10.
PreviewFilter random_filter(int past, int future, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  PreviewFilter f = PreviewFilter::identity(3, past, future);
  for (Eigen::MatrixXd& k : f.gain) {
    for (Eigen::Index i = 0; i < k.size(); ++i) k.data()[i] = u(rng);
  }
  return f;
}

CompliantForceLawConfig config(bool end_effector) {
  CompliantForceLawConfig c;
  c.feedforward.robot = kCompliantGantryRobot;
  c.feedforward.axes = {"x", "y", "z"};
  c.feedforward.period_ns = 4'000'000;
  c.feedforward.robot_level = random_filter(0, 30, 1);
  c.feedforward.end_effector = random_filter(10, 20, 2);
  c.feedforward.sensor_compliance_m_n = Vec3::Constant(2.5e-5);
  c.feedforward.tool.acceleration_gain(2, 2) = -4.0 * 2.5e-5;  // a 4 kg tool along z
  c.end_effector_feedforward = end_effector;
  c.tcp_offset_m = Vec3(0.0, 0.0, -0.15);
  c.object_stiffness_n_m = 1.0e6;
  c.period_s = 0.004;
  return c;
}

/// The back-and-forth path of the study as axis positions (3×N).
Eigen::MatrixXd axis_path() {
  const CompliantScenario s = default_scenario();
  return back_and_forth_z(s).colwise() - s.robot.mount.tcp_m;
}

void expect_preview_equals_offline(bool end_effector) {
  const CompliantForceLawConfig c = config(end_effector);
  CompliantForceLaw law(c);
  const Eigen::MatrixXd q_ref = axis_path();
  // Offline: x_t = q_ref + o, x_d = K_e[x_t], q_c = K_r[x_d − o], the ends held.
  const Eigen::MatrixXd x_t = q_ref.colwise() + c.tcp_offset_m;
  const Eigen::MatrixXd x_d = end_effector ? c.feedforward.end_effector.apply(x_t) : x_t;
  const Eigen::MatrixXd q_c = c.feedforward.robot_level.apply(x_d.colwise() - c.tcp_offset_m);
  const int delay = law.delay_cycles();
  EXPECT_EQ(delay, end_effector ? 50 : 30);

  JointState state;
  state.resize(3);
  state.position = q_ref.col(0);
  law.reset(state);
  JointReference r;
  r.resize(3);
  JointVector tau;
  double worst = 0.0;
  for (Eigen::Index k = 0; k + delay < q_ref.cols(); ++k) {
    r.position = q_ref.col(k + delay);  // the cycle's reference is the path `delay` samples ahead
    ASSERT_EQ(law.update(r, state, c.period_s, tau), LawStatus::kOk);
    worst = std::max(worst, (law.command().position - q_c.col(k)).cwiseAbs().maxCoeff());
    EXPECT_LE((law.target() - x_t.col(k)).cwiseAbs().maxCoeff(), 1e-12) << k;
    EXPECT_EQ(tau.norm(), 0.0);
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(CompliantForceLaw, PreviewInTheCycleEqualsTheFiltersOnTheWholePath) { expect_preview_equals_offline(true); }

TEST(CompliantForceLaw, RobotLevelOnlyEqualsItsFilterOnTheWholePath) { expect_preview_equals_offline(false); }

TEST(CompliantForceLaw, ForceTargetStartsFromTheCommandAndHandsBackAtTheApproachSpeed) {
  const CompliantForceLawConfig c = config(true);
  CompliantForceLaw law(c);
  JointState state;
  state.resize(3);
  state.position = Vec3(0.4, 0.3, 0.5);
  law.reset(state);
  JointReference r;
  r.resize(3);
  r.position = state.position;
  JointVector tau;
  ASSERT_EQ(law.update(r, state, c.period_s, tau), LawStatus::kOk);
  EXPECT_EQ(law.set_force_target(3, 10.0), ImpedanceCheck::kBadAxis);
  EXPECT_EQ(law.set_force_target(2, std::nan("")), ImpedanceCheck::kNonFinite);
  EXPECT_EQ(law.set_force_target(2, 0.0), ImpedanceCheck::kNonPositive);
  ASSERT_EQ(law.set_force_target(2, 40.0), ImpedanceCheck::kOk);
  // In free space (no displacement) the force law runs towards the object at its rate limit.
  const double mass = 4.0;  // −G_zz / C_s
  const double speed = approach_speed(40.0, c.impact_fraction, c.object_stiffness_n_m, mass);
  double z = law.command().position[2];
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(law.update(r, state, c.period_s, tau), LawStatus::kOk);
    EXPECT_NEAR(law.command().position[2], z - speed * c.period_s, 1e-12);  // down: f_d > 0 pushes up
    z = law.command().position[2];
    EXPECT_EQ(law.command().position[0], 0.4);
  }
  EXPECT_EQ(law.tracked().position[2], z);  // an axis under force tracks its own command
  ASSERT_EQ(law.clear_force_target(2), ImpedanceCheck::kOk);
  int cycles = 0;
  while (law.command().position[2] != 0.5 && cycles < 1000) {
    const double before = law.command().position[2];
    ASSERT_EQ(law.update(r, state, c.period_s, tau), LawStatus::kOk);
    EXPECT_LE(law.command().position[2] - before, speed * c.period_s + 1e-15);
    ++cycles;
  }
  EXPECT_EQ(cycles, 20);  // back the way it came, at the same speed
}

}  // namespace
}  // namespace motion::control
