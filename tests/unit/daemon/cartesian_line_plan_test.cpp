// The command check of `motionctl move --cartesian` on both kinds of robot with kinematics: the
// delta-3's closed form and a serial chain's damped least squares (the UR5 example). A line
// within reach is timed so that no axis exceeds its limits; one that leaves the workspace is
// refused with where and why; a group without kinematics has none.
#include <gtest/gtest.h>

#include <cmath>

#include "config/loader.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/cartesian_limits.hpp"
#include "daemon/assembly/kinematics_factory.hpp"
#include "daemon/cycle/cartesian_path.hpp"

namespace motion::daemon {
namespace {

config::Config example(const std::string& name) { return config::load_file(MOTION_CONFIG_SOURCE_DIR "/examples/" + name); }

/// Walks the accepted line again at its planned duration: every axis within its limits, and the
/// line ends where it was asked to.
void expect_within_limits(control::Kinematics& kin, const control::JointVector& from, const control::Vec3& target,
                          double duration_s, const control::JointLimits& limits) {
  control::TaskPose start;
  ASSERT_EQ(kin.forward(from, start), control::KinematicsStatus::kOk);
  control::CartesianCurve curve = control::CartesianCurve::line(start.position_m, start.position_m);
  control::ArcTimeLaw law;
  ASSERT_TRUE(make_line(start.position_m, target, duration_s, curve, law));
  control::CartesianTrajectory line(kin, curve, law);
  ASSERT_EQ(line.check(from).status, control::KinematicsStatus::kOk);
  const JointPeaks peaks = joint_peaks(line, kin.dof(), 1e-3);
  for (Eigen::Index i = 0; i < kin.dof(); ++i) {
    EXPECT_LE(peaks.velocity_rad_s[static_cast<std::size_t>(i)], limits.velocity[i]) << i;
    EXPECT_LE(peaks.acceleration_rad_s2[static_cast<std::size_t>(i)], limits.acceleration[i]) << i;
  }
  control::JointReference end;
  end.resize(kin.dof());
  ASSERT_EQ(line.sample(duration_s, end), control::KinematicsStatus::kOk);
  control::TaskPose there;
  ASSERT_EQ(kin.forward(end.position, there), control::KinematicsStatus::kOk);
  EXPECT_LT((there.position_m - target).norm(), 1e-9);
}

TEST(CartesianLinePlan, DeltaLineIsTimedWithinTheLimitsAndAFarOneIsRefused) {
  const config::Config c = example("delta_circle.yaml");
  auto kin = group_kinematics(c, c.groups[0]);
  ASSERT_TRUE(kin);
  const control::JointLimits limits = group_joint_limits(c, c.groups[0]);
  const control::JointVector home = control::JointVector::Zero(3);
  const control::Vec3 target(0.03, 0.02, -0.5);
  const LinePlan plan = plan_cartesian_line(*kin, home, target, 0.0, limits, c.groups[0].axes);
  ASSERT_TRUE(plan.refusal.empty()) << plan.refusal;
  expect_within_limits(*kin, home, target, plan.duration_s, limits);
  // Shorter than the limits allow: refused, with the shortest time named.
  const LinePlan quick = plan_cartesian_line(*kin, home, target, 0.5 * plan.duration_s / 1.05, limits, c.groups[0].axes);
  EXPECT_NE(quick.refusal.find("needs at least"), std::string::npos) << quick.refusal;
  const LinePlan far = plan_cartesian_line(*kin, home, control::Vec3(0.6, 0.0, -0.5), 0.0, limits, c.groups[0].axes);
  EXPECT_NE(far.refusal.find("is refused"), std::string::npos) << far.refusal;
}

TEST(CartesianLinePlan, SerialChainLineIsTimedWithinTheLimitsAndAFarOneIsRefused) {
  const config::Config c = example("ur5_ctc.yaml");
  auto kin = group_kinematics(c, c.groups[0]);
  ASSERT_TRUE(kin);
  EXPECT_EQ(kin->task_dim(), 3);
  const control::JointLimits limits = group_joint_limits(c, c.groups[0]);
  control::JointVector from(6);
  from << 0.5, -1.0, 1.0, -0.3, 0.2, -0.3;  // the example's second waypoint: away from the stretched arm
  control::TaskPose start;
  ASSERT_EQ(kin->forward(from, start), control::KinematicsStatus::kOk);
  const control::Vec3 target = start.position_m + control::Vec3(0.05, -0.03, 0.04);
  const LinePlan plan = plan_cartesian_line(*kin, from, target, 0.0, limits, c.groups[0].axes);
  ASSERT_TRUE(plan.refusal.empty()) << plan.refusal;
  expect_within_limits(*kin, from, target, plan.duration_s, limits);
  // 5 m away: on the way the arm stretches to the edge of its workspace, a singular pose, and
  // the line is refused there, before it would leave the reach.
  const LinePlan far = plan_cartesian_line(*kin, from, control::Vec3(5.0, 0.0, 0.0), 0.0, limits, c.groups[0].axes);
  EXPECT_NE(far.refusal.find("singular pose at s = "), std::string::npos) << far.refusal;
}

TEST(CartesianLinePlan, TheClosedFormTwoLinkHasNoKinematics) {
  const config::Config c = example("two_link_ctc.yaml");
  EXPECT_FALSE(group_kinematics(c, c.groups[0]));
  EXPECT_NE(no_kinematics_reason(c, c.groups[0]).find("no kinematics"), std::string::npos);
}

}  // namespace
}  // namespace motion::daemon
