// Hexa delta: closed-form IK against Newton–Raphson FK both ways, the Jacobian and J̇q̇ against
// finite differences of FK, and the solver's failures as values.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "control/kinematics/hexa_kinematics.hpp"

namespace motion::control {
namespace {

/// A pose near home: position offset and a rotation vector, both uniform in ±scale.
TaskPose random_pose(const HexaKinematics& kin, std::mt19937_64& rng, double offset_m, double angle_rad) {
  std::uniform_real_distribution<double> off(-offset_m, offset_m), ang(-angle_rad, angle_rad);
  TaskPose pose = kin.home();
  pose.position_m += Vec3(off(rng), off(rng), off(rng));
  const Vec3 rv(ang(rng), ang(rng), ang(rng));
  pose.rotation = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
  return pose;
}

/// The rotation vector of R (log map), for orientation errors and differences.
Vec3 rotation_vector(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

TEST(HexaKinematics, FkOfIkIsTheIdentityOverPosesAroundHome) {
  HexaKinematics kin{HexaGeometry{}};
  std::mt19937_64 rng(3);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const TaskPose target = random_pose(kin, rng, 0.08, 0.25);
    JointVector q;
    if (kin.inverse(target, JointVector::Zero(6), q) != KinematicsStatus::kOk || kin.singularity(q).singular) continue;
    kin.set_warm_start(kin.home());
    TaskPose back;
    ASSERT_EQ(kin.forward(q, back), KinematicsStatus::kOk) << "trial " << trial;
    EXPECT_LT((back.position_m - target.position_m).norm(), 1e-12);
    EXPECT_LT(rotation_vector(back.rotation.transpose() * target.rotation).norm(), 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

TEST(HexaKinematics, IkOfFkIsTheIdentityOnJointsAroundHome) {
  // The robot's joint positions are the image of its IK: draw them as IK of random poses.
  HexaKinematics kin{HexaGeometry{}};
  std::mt19937_64 rng(4);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    JointVector q;
    if (kin.inverse(random_pose(kin, rng, 0.08, 0.25), JointVector::Zero(6), q) != KinematicsStatus::kOk) continue;
    kin.set_warm_start(kin.home());
    TaskPose pose;
    if (kin.forward(q, pose) != KinematicsStatus::kOk || kin.singularity(q).singular) continue;
    JointVector back;
    ASSERT_EQ(kin.inverse(pose, q, back), KinematicsStatus::kOk);
    EXPECT_LT((back - q).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

TEST(HexaKinematics, HomeIsWellConditioned) {
  HexaKinematics kin{HexaGeometry{}};
  JointVector q;
  ASSERT_EQ(kin.inverse(kin.home(), JointVector::Zero(6), q), KinematicsStatus::kOk);
  EXPECT_LT(q.cwiseAbs().maxCoeff(), 1e-12) << "home is θ = 0 by construction";
  const SingularityMeasure s = kin.singularity(q);
  EXPECT_FALSE(s.singular);
  EXPECT_GT(s.inverse_condition, 0.05);
}

TEST(HexaKinematics, JacobianMatchesFiniteDifferencesOfFk) {
  HexaKinematics kin{HexaGeometry{}};
  std::mt19937_64 rng(8);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q;
    ASSERT_EQ(kin.inverse(random_pose(kin, rng, 0.05, 0.15), JointVector::Zero(6), q), KinematicsStatus::kOk);
    TaskJacobian j;
    ASSERT_EQ(kin.jacobian(q, j), KinematicsStatus::kOk);
    for (int c = 0; c < 6; ++c) {
      JointVector qp = q, qm = q;
      qp[c] += h;
      qm[c] -= h;
      TaskPose a, b;
      ASSERT_EQ(kin.forward(qp, a), KinematicsStatus::kOk);
      ASSERT_EQ(kin.forward(qm, b), KinematicsStatus::kOk);
      Vec6 fd;
      fd.head<3>() = (a.position_m - b.position_m) / (2.0 * h);
      fd.tail<3>() = rotation_vector(a.rotation * b.rotation.transpose()) / (2.0 * h);  // world-frame ω
      EXPECT_LT((j.col(c) - fd).norm(), 1e-6 * (1.0 + fd.norm())) << "trial " << trial << " column " << c;
    }
  }
}

TEST(HexaKinematics, JdotQdotMatchesTheSecondDerivativeOfFk) {
  HexaKinematics kin{HexaGeometry{}};
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  const double h = 1e-4;
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q, qd(6);
    ASSERT_EQ(kin.inverse(random_pose(kin, rng, 0.05, 0.15), JointVector::Zero(6), q), KinematicsStatus::kOk);
    for (int i = 0; i < 6; ++i) qd[i] = rate(rng);
    TaskVector bias;
    ASSERT_EQ(kin.jacobian_dot_times_qdot(q, qd, bias), KinematicsStatus::kOk);
    // Twist along θ(t) = θ + t θ̇ at ±h by J, then its central difference: ẍ = J̇θ̇ (θ̈ = 0).
    TaskJacobian jp, jm;
    ASSERT_EQ(kin.jacobian(q + h * qd, jp), KinematicsStatus::kOk);
    ASSERT_EQ(kin.jacobian(q - h * qd, jm), KinematicsStatus::kOk);
    const TaskVector fd = (jp * qd - jm * qd) / (2.0 * h);
    EXPECT_LT((bias - fd).norm(), 1e-5 * (1.0 + fd.norm())) << "trial " << trial;
  }
}

TEST(HexaKinematics, NewtonFailureIsReportedAsAValue) {
  HexaGeometry g;
  g.fk_max_iterations = 1;
  HexaKinematics capped{g};
  HexaKinematics full{HexaGeometry{}};
  std::mt19937_64 rng(2);
  JointVector q;
  ASSERT_EQ(full.inverse(random_pose(full, rng, 0.08, 0.3), JointVector::Zero(6), q), KinematicsStatus::kOk);
  TaskPose pose;
  pose.position_m = Vec3(1.0, 2.0, 3.0);
  EXPECT_EQ(capped.forward(q, pose), KinematicsStatus::kNoConvergence);
  EXPECT_EQ(pose.position_m, Vec3(1.0, 2.0, 3.0)) << "the pose is written only on success";
  EXPECT_EQ(full.forward(q, pose), KinematicsStatus::kOk);
  EXPECT_LE(full.last_iterations(), g.fk_max_iterations + 24);
  // Started on the far side of the base, Newton may find the mirrored (upper) assembly; the
  // solver refuses it rather than report a platform above its base.
  TaskPose mirrored = full.home();
  mirrored.position_m.z() = -mirrored.position_m.z();
  full.set_warm_start(mirrored);
  const KinematicsStatus s = full.forward(q, pose);
  if (s == KinematicsStatus::kOk) {
    EXPECT_LT(pose.position_m.z(), 0.0);
  } else {
    EXPECT_EQ(s, KinematicsStatus::kNoConvergence);
  }
  JointVector nan = JointVector::Zero(6);
  nan[2] = std::nan("");
  EXPECT_EQ(full.forward(nan, pose), KinematicsStatus::kNonFinite);
}

TEST(HexaKinematics, OutOfReachPoseIsRefused) {
  HexaKinematics kin{HexaGeometry{}};
  TaskPose far = kin.home();
  far.position_m.z() -= 1.0;
  JointVector q;
  EXPECT_EQ(kin.inverse(far, JointVector::Zero(6), q), KinematicsStatus::kUnreachable);
}

}  // namespace
}  // namespace motion::control
