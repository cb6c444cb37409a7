// Cartesian paths through a robot's kinematics: the reference reproduces the path, its rates
// are consistent, and a path that leaves the workspace or nears a singularity never starts.
#include <gtest/gtest.h>

#include <cmath>

#include "control/kinematics/delta3_kinematics.hpp"
#include "control/kinematics/hexa_kinematics.hpp"
#include "control/trajectory/cartesian_trajectory.hpp"

namespace motion::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The report's circle: radius 0.1 m about (0, 0, −0.6), traced clockwise seen from above.
CartesianCurve report_circle() {
  return CartesianCurve::circle(Vec3(0.0, 0.0, -0.6), 0.1, Vec3(0.0, 0.0, -1.0), Vec3(0.0, 1.0, 0.0), 2.0 * kPi);
}

JointVector start_joints(Delta3Kinematics& kin, const Vec3& p) {
  Vec3 theta;
  EXPECT_EQ(kin.inverse_position(p, theta), KinematicsStatus::kOk);
  JointVector q(3);
  q = theta;
  return q;
}

TEST(CartesianCurve, CircleStartsOnItsStartDirectionAndTurnsAboutItsNormal) {
  const CartesianCurve c = report_circle();
  EXPECT_NEAR(c.length_m(), 0.2 * kPi, 1e-15);
  EXPECT_LT((c.at(0.0).position_m - Vec3(0.0, 0.1, -0.6)).norm(), 1e-15);
  // x = r sin φ, y = r cos φ: a quarter turn later it is at +x.
  EXPECT_LT((c.at(0.05 * kPi).position_m - Vec3(0.1, 0.0, -0.6)).norm(), 1e-15);
  for (double s = 0.0; s < c.length_m(); s += 0.01) {
    const CurvePoint p = c.at(s);
    EXPECT_NEAR(p.tangent.norm(), 1.0, 1e-15);
    EXPECT_NEAR(p.curvature_per_m.norm(), 10.0, 1e-12);
  }
  EXPECT_THROW(CartesianCurve::circle(Vec3::Zero(), 0.0, Vec3::UnitZ(), Vec3::UnitX(), 1.0), std::invalid_argument);
  EXPECT_THROW(CartesianCurve::circle(Vec3::Zero(), 0.1, Vec3::UnitZ(), Vec3::UnitZ(), 1.0), std::invalid_argument);
}

TEST(ArcTimeLaw, RestToRestLawsCoverTheLengthInTheirDuration) {
  ArcTimeLaw quintic, trapezoid, scurve;
  ASSERT_EQ(quintic.plan_quintic(0.3, 1.5), PlanStatus::kOk);
  ASSERT_EQ(trapezoid.plan_trapezoid(0.3, 0.4, 2.0), PlanStatus::kOk);
  ASSERT_EQ(scurve.plan_scurve(0.3, 0.4, 2.0, 30.0), PlanStatus::kOk);
  for (const ArcTimeLaw* law : {&quintic, &trapezoid, &scurve}) {
    EXPECT_NEAR(law->sample(0.0).s_m, 0.0, 1e-15);
    EXPECT_NEAR(law->sample(law->duration()).s_m, 0.3, 1e-12);
    EXPECT_NEAR(law->sample(law->duration()).v_m_s, 0.0, 1e-12);
    // ṡ is the derivative of s.
    const double h = 1e-6;
    for (double t = 0.05; t < law->duration() - 0.05; t += 0.05) {
      EXPECT_NEAR(law->sample(t).v_m_s, (law->sample(t + h).s_m - law->sample(t - h).s_m) / (2 * h), 1e-6);
    }
  }
  EXPECT_NEAR(quintic.sample(0.75).v_m_s, 15.0 * 0.3 / (8.0 * 1.5), 1e-12);  // peak 15D/(8T)
  EXPECT_EQ(quintic.plan_quintic(0.3, 0.0), PlanStatus::kInvalidInput);
}

TEST(CartesianTrajectory, TheCircleMapsToJointsThatReproduceIt) {
  Delta3Kinematics kin{Delta3Geometry{}};
  const CartesianCurve circle = report_circle();
  ArcTimeLaw law;
  ASSERT_EQ(law.plan_quintic(circle.length_m(), 3.0), PlanStatus::kOk);
  CartesianTrajectory traj(kin, circle, law);
  const PathCheck check = traj.check(start_joints(kin, circle.at(0.0).position_m));
  ASSERT_EQ(check.status, KinematicsStatus::kOk) << describe(check);
  EXPECT_GT(check.samples, 1000);
  JointReference ref, later;
  TaskJacobian j;
  const double h = 1e-5;
  for (double t = 0.0; t <= 3.0; t += 0.01) {
    ASSERT_EQ(traj.sample(t, ref), KinematicsStatus::kOk);
    Vec3 p, v, a;
    traj.desired(t, p, v, a);
    TaskPose pose;
    ASSERT_EQ(kin.forward(ref.position, pose), KinematicsStatus::kOk);
    EXPECT_LT((pose.position_m - p).norm(), 1e-12);
    ASSERT_EQ(kin.jacobian(ref.position, j), KinematicsStatus::kOk);
    EXPECT_LT((j * ref.velocity - v).norm(), 1e-12 * (1.0 + v.norm()));
    // q̈ is the derivative of q̇.
    if (t > h && t < 3.0 - h) {
      JointReference before;
      ASSERT_EQ(traj.sample(t + h, later), KinematicsStatus::kOk);
      ASSERT_EQ(traj.sample(t - h, before), KinematicsStatus::kOk);
      const JointVector fd = (later.velocity - before.velocity) / (2 * h);
      EXPECT_LT((ref.acceleration - fd).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + fd.norm())) << "t " << t;
    }
  }
}

TEST(CartesianTrajectory, TheHexaKeepsItsOrientationAlongALine) {
  HexaKinematics kin{HexaGeometry{}};
  const Vec3 a = kin.home().position_m, b = a + Vec3(0.05, -0.03, -0.04);
  const CartesianCurve line = CartesianCurve::line(a, b);
  ArcTimeLaw law;
  ASSERT_EQ(law.plan_trapezoid(line.length_m(), 0.2, 1.0), PlanStatus::kOk);
  CartesianTrajectory traj(kin, line, law);
  ASSERT_EQ(traj.check(JointVector::Zero(6)).status, KinematicsStatus::kOk);
  JointReference ref;
  TaskJacobian j;
  for (double t = 0.0; t <= traj.duration_s(); t += 0.02) {
    ASSERT_EQ(traj.sample(t, ref), KinematicsStatus::kOk);
    ASSERT_EQ(kin.jacobian(ref.position, j), KinematicsStatus::kOk);
    const TaskVector twist = j * ref.velocity;
    EXPECT_LT(twist.tail<3>().norm(), 1e-12);  // no turning
    Vec3 p, v, acc;
    traj.desired(t, p, v, acc);
    EXPECT_LT((twist.head<3>() - v).norm(), 1e-12);
  }
}

TEST(CartesianTrajectory, AnUnreachableTargetIsRefusedAndNothingMoves) {
  Delta3Kinematics kin{Delta3Geometry{}};
  const Vec3 start(0.0, 0.0, -0.6), target(0.0, 0.0, -1.3);
  Vec3 theta;
  ASSERT_EQ(kin.inverse_position(target, theta), KinematicsStatus::kUnreachable);
  const CartesianCurve line = CartesianCurve::line(start, target);
  ArcTimeLaw law;
  ASSERT_EQ(law.plan_quintic(line.length_m(), 2.0), PlanStatus::kOk);
  CartesianTrajectory traj(kin, line, law);
  const JointVector seed = start_joints(kin, start);
  const PathCheck check = traj.check(seed);
  // On the way down the arms meet their lower limit before the forearms run out of reach:
  // the first obstacle met is the reason given.
  EXPECT_NE(check.status, KinematicsStatus::kOk);
  EXPECT_FALSE(traj.accepted());
  EXPECT_GT(check.arc_m, 0.0);
  EXPECT_LT(check.arc_m, line.length_m());
  EXPECT_NE(describe(check).find(to_string(check.status)), std::string::npos) << describe(check);
  JointReference ref;
  for (double t : {0.0, 0.5, 1.9}) {
    EXPECT_NE(traj.sample(t, ref), KinematicsStatus::kOk);
    EXPECT_EQ(ref.position, seed);
    EXPECT_EQ(ref.velocity, JointVector::Zero(3));
    EXPECT_EQ(ref.acceleration, JointVector::Zero(3));
  }
}

TEST(CartesianTrajectory, APathCrossingTheWorkspaceBoundaryIsRefusedWhereItCrosses) {
  // Joint limits opened and the threshold made tiny, so the only thing in the way is reach.
  Delta3Geometry g;
  g.joint_min_rad = -3.1;
  g.joint_max_rad = 3.1;
  g.singularity_threshold = 1e-9;
  Delta3Kinematics kin{g};
  // A circle of 0.35 m about the axis: it starts inside and sweeps out past the reach of arm 0
  // (which ends where |p + (R_p − R_b) u₀| = L_u + L_f, at x ≈ −0.33 m on this circle's plane).
  const CartesianCurve circle =
      CartesianCurve::circle(Vec3(0.0, 0.0, -0.6), 0.35, Vec3(0.0, 0.0, 1.0), Vec3(0.0, 1.0, 0.0), 2.0 * kPi);
  ArcTimeLaw law;
  ASSERT_EQ(law.plan_quintic(circle.length_m(), 4.0), PlanStatus::kOk);
  CartesianTrajectory traj(kin, circle, law);
  const PathCheck check = traj.check(start_joints(kin, circle.at(0.0).position_m));
  EXPECT_EQ(check.status, KinematicsStatus::kUnreachable) << describe(check);
  EXPECT_GT(check.arc_m, 0.0);
  EXPECT_LT(check.arc_m, circle.length_m());
  EXPECT_FALSE(traj.accepted());
  // The first refused sample is just past the boundary: the previous one is reachable.
  Vec3 theta;
  EXPECT_EQ(kin.inverse_position(circle.at(check.arc_m * (check.samples - 2.0) / (check.samples - 1.0)).position_m, theta),
            KinematicsStatus::kOk);
  // The robot as it is (joint limits, threshold 0.05) refuses the same circle too.
  Delta3Kinematics real{Delta3Geometry{}};
  CartesianTrajectory as_built(real, circle, law);
  EXPECT_NE(as_built.check(start_joints(kin, circle.at(0.0).position_m)).status, KinematicsStatus::kOk);
}

TEST(CartesianTrajectory, APathNearerASingularityThanTheThresholdIsRefused) {
  // The same robot with a demanding threshold: the centre is fine, the rim is not.
  Delta3Geometry g;
  g.singularity_threshold = 0.3;
  Delta3Kinematics kin{g};
  JointVector centre = start_joints(kin, Vec3(0.0, 0.0, -0.6));
  ASSERT_FALSE(kin.singularity(centre).singular);
  const CartesianCurve line = CartesianCurve::line(Vec3(0.0, 0.0, -0.6), Vec3(0.3, 0.0, -0.6));
  ArcTimeLaw law;
  ASSERT_EQ(law.plan_quintic(line.length_m(), 2.0), PlanStatus::kOk);
  CartesianTrajectory traj(kin, line, law);
  const PathCheck check = traj.check(centre);
  EXPECT_EQ(check.status, KinematicsStatus::kSingular) << describe(check);
  EXPECT_LT(check.min_inverse_condition, 0.3);
}

/// A Cartesian robot q = x whose IK changes branch (q₀ → −q₀) past x₀ = 0.05: the jump a
/// delta makes when a path crosses a singularity between two samples.
class BranchFlipKinematics final : public Kinematics {
 public:
  Eigen::Index dof() const noexcept override { return 3; }
  Eigen::Index task_dim() const noexcept override { return 3; }
  KinematicsStatus forward(const JointVector& q, TaskPose& pose) noexcept override {
    pose.position_m = Vec3(std::abs(q[0]), q[1], q[2]);
    return KinematicsStatus::kOk;
  }
  KinematicsStatus jacobian(const JointVector& q, TaskJacobian& j) noexcept override {
    j.setIdentity(3, 3);
    j(0, 0) = q[0] < 0.0 ? -1.0 : 1.0;
    return KinematicsStatus::kOk;
  }
  KinematicsStatus jacobian_dot_times_qdot(const JointVector&, const JointVector&, TaskVector& b) noexcept override {
    b.setZero(3);
    return KinematicsStatus::kOk;
  }
  KinematicsStatus inverse(const TaskPose& pose, const JointVector&, JointVector& q) noexcept override {
    q = pose.position_m;
    if (pose.position_m.x() > 0.05) q[0] = -q[0];
    return KinematicsStatus::kOk;
  }
  SingularityMeasure singularity(const JointVector&) noexcept override { return {1.0, false}; }
};

TEST(CartesianTrajectory, AChangeOfIkBranchBetweenSamplesIsRefused) {
  BranchFlipKinematics kin;
  const CartesianCurve line = CartesianCurve::line(Vec3(0.0, 0.0, 0.0), Vec3(0.1, 0.0, 0.0));
  ArcTimeLaw law;
  ASSERT_EQ(law.plan_quintic(line.length_m(), 1.0), PlanStatus::kOk);
  CartesianTrajectory traj(kin, line, law);
  const PathCheck check = traj.check(JointVector::Zero(3));
  EXPECT_EQ(check.status, KinematicsStatus::kSingular);
  EXPECT_TRUE(check.branch_jump);
  EXPECT_NEAR(check.arc_m, 0.05, 1e-3);
}

}  // namespace
}  // namespace motion::control
