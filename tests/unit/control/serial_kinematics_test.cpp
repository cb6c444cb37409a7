// Serial-chain kinematics against its own definitions: finite differences of FK for J and
// J̇q̇, IK as the inverse of FK, joint limits, reach, singular poses, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "chain_fixtures.hpp"
#include "control/kinematics/orientation_error.hpp"
#include "control/kinematics/serial_kinematics.hpp"
#include "ur5_fixture.hpp"

namespace motion::control {
namespace {

using test::ur5_kinematics_config;
using test::ur5_yaml;

TaskPose pose_at(SerialKinematics& k, const JointVector& q) {
  TaskPose p;
  EXPECT_EQ(k.forward(q, p), KinematicsStatus::kOk);
  return p;
}

/// Task-space difference b − a: position, then the base-frame rotation vector from a to b.
TaskVector difference(const TaskPose& a, const TaskPose& b, Eigen::Index task_dim) {
  TaskVector d(task_dim);
  d.head<3>() = b.position_m - a.position_m;
  if (task_dim == 6) d.tail<3>() = orientation_error(b.rotation, a.rotation);
  return d;
}

TEST(OrientationError, IsTheRotationVectorAlsoNearHalfATurn) {
  const Vec3 axis = Vec3(1.0, -2.0, 0.5).normalized();
  for (double angle : {0.0, 1e-9, 0.3, 2.0, std::numbers::pi - 1e-7}) {
    const Mat3 r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((rotation_vector(r) - angle * axis).norm(), 1e-9) << angle;
  }
}

TEST(SerialKinematics, JacobianMatchesFiniteDifferencesOfForwardKinematics) {
  for (Eigen::Index task_dim : {3, 6}) {
    SerialKinematics k(ur5_yaml(), ur5_kinematics_config(task_dim));
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
      const JointVector q = test::random_vector(rng, 6, 3.0);
      TaskJacobian j;
      ASSERT_EQ(k.jacobian(q, j), KinematicsStatus::kOk);
      ASSERT_EQ(j.rows(), task_dim);
      const double h = 1e-6;
      for (Eigen::Index c = 0; c < 6; ++c) {
        JointVector qp = q, qm = q;
        qp[c] += h;
        qm[c] -= h;
        const TaskVector fd = difference(pose_at(k, qm), pose_at(k, qp), task_dim) / (2.0 * h);
        EXPECT_LT((j.col(c) - fd).norm(), 1e-8) << "task " << task_dim << " column " << c;
      }
    }
  }
}

TEST(SerialKinematics, JdotQdotMatchesFiniteDifferencesOfTheJacobian) {
  for (Eigen::Index task_dim : {3, 6}) {
    SerialKinematics k(ur5_yaml(), ur5_kinematics_config(task_dim));
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 20; ++trial) {
      const JointVector q = test::random_vector(rng, 6, 3.0);
      const JointVector qd = test::random_vector(rng, 6, 2.0);
      TaskVector jdq;
      ASSERT_EQ(k.jacobian_dot_times_qdot(q, qd, jdq), KinematicsStatus::kOk);
      // d/dt (J(q(t))) q̇ along q(t) = q + t q̇.
      const double h = 1e-6;
      TaskJacobian jp, jm;
      k.jacobian(q + h * qd, jp);
      k.jacobian(q - h * qd, jm);
      const TaskVector fd = (jp - jm) * qd / (2.0 * h);
      EXPECT_LT((jdq - fd).norm(), 1e-7 * (1.0 + fd.norm())) << "task " << task_dim;
    }
  }
}

TEST(SerialKinematics, JdotQdotOfAPrismaticChainHasItsCoriolisTerm) {
  // A turntable carrying a radial slide: the slider's acceleration at q̈ = 0 is
  // −r θ̇² (centripetal, radial) + 2 ṙ θ̇ (Coriolis, tangential), in closed form.
  ChainJointSpec turn, slide;
  turn.name = "turn";
  turn.link_name = "table";
  turn.link.mass_kg = 1.0;
  turn.link.inertia_kgm2 = Mat3::Identity() * 0.1;
  slide = turn;
  slide.name = "slide";
  slide.link_name = "carriage";
  slide.type = JointType::kPrismatic;
  slide.axis = Vec3::UnitX();
  const ChainModel model("slide", {turn, slide}, Vec3(0.0, 0.0, -9.81));
  SerialKinematicsConfig c;
  c.task_dim = 3;
  SerialKinematics k(model, c);
  JointVector q(2), qd(2);
  q << 0.0, 0.4;
  qd << 1.5, 0.3;
  TaskVector a;
  ASSERT_EQ(k.jacobian_dot_times_qdot(q, qd, a), KinematicsStatus::kOk);
  EXPECT_NEAR(a[0], -0.4 * 1.5 * 1.5, 1e-12);
  EXPECT_NEAR(a[1], 2.0 * 0.3 * 1.5, 1e-12);
  EXPECT_NEAR(a[2], 0.0, 1e-12);
}

TEST(SerialKinematics, InverseOfForwardIsTheIdentity) {
  for (Eigen::Index task_dim : {3, 6}) {
    SerialKinematics k(ur5_yaml(), ur5_kinematics_config(task_dim));
    std::mt19937_64 rng(3);
    int solved = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const JointVector q = test::random_vector(rng, 6, 2.5);
      if (k.singularity(q).singular) continue;  // the local inverse is unique only off singularities
      const TaskPose target = pose_at(k, q);
      const JointVector seed = q + test::random_vector(rng, 6, 0.1);
      JointVector out = JointVector::Constant(6, 99.0);
      ASSERT_EQ(k.inverse(target, seed, out), KinematicsStatus::kOk) << "trial " << trial;
      const TaskPose reached = pose_at(k, out);
      EXPECT_LT((reached.position_m - target.position_m).norm(), 1e-10);
      if (task_dim == 6) {
        EXPECT_LT(orientation_error(reached.rotation, target.rotation).norm(), 1e-10);
        EXPECT_LT((out - q).norm(), 1e-8);  // the same branch as the seed's
      }
      ++solved;
    }
    EXPECT_GT(solved, 30);
  }
}

TEST(SerialKinematics, InverseHonoursJointLimits) {
  SerialKinematicsConfig c = ur5_kinematics_config(6);
  // The wrist may turn only within ±0.5 rad around the down pose's values.
  const JointVector home = test::ur5_down_pose();
  for (Eigen::Index i = 3; i < 6; ++i) {
    c.lower_limit[i] = home[i] - 0.5;
    c.upper_limit[i] = home[i] + 0.5;
  }
  SerialKinematics k(ur5_yaml(), c);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q = home + test::random_vector(rng, 6, 0.3);
    const TaskPose target = pose_at(k, q);
    JointVector out;
    ASSERT_EQ(k.inverse(target, home, out), KinematicsStatus::kOk);
    for (Eigen::Index i = 0; i < 6; ++i) {
      EXPECT_GE(out[i], c.lower_limit[i]);
      EXPECT_LE(out[i], c.upper_limit[i]);
    }
  }
  // A pose that needs the last wrist joint 1.2 rad away: reachable, but not within the limits.
  JointVector q = home;
  q[5] += 1.2;
  const TaskPose target = pose_at(k, q);
  JointVector out = JointVector::Constant(6, 42.0);
  EXPECT_EQ(k.inverse(target, home, out), KinematicsStatus::kOutsideLimits);
  EXPECT_EQ(out, JointVector::Constant(6, 42.0));  // nothing written
}

TEST(SerialKinematics, RevoluteSolutionsAreFoundAWholeTurnAwayInsideTheLimits) {
  SerialKinematicsConfig c = ur5_kinematics_config(6);
  c.lower_limit[0] = 3.5;  // the base joint may only sit in [3.5, 4.5] rad
  c.upper_limit[0] = 4.5;
  SerialKinematics k(ur5_yaml(), c);
  JointVector q = test::ur5_down_pose();
  q[0] = 4.0;
  const TaskPose target = pose_at(k, q);
  JointVector seed = q;
  seed[0] = 4.0 - 2.0 * std::numbers::pi;  // the same pose one turn back, outside the limits
  JointVector out;
  ASSERT_EQ(k.inverse(target, seed, out), KinematicsStatus::kOk);
  EXPECT_NEAR(out[0], 4.0, 1e-8);
  EXPECT_LT((pose_at(k, out).position_m - target.position_m).norm(), 1e-10);
}

TEST(SerialKinematics, UnreachableTargetsAreReportedAndNothingIsWritten) {
  SerialKinematics k(ur5_yaml(), ur5_kinematics_config(3));
  JointVector out = JointVector::Constant(6, 7.0);
  TaskPose far;
  far.position_m = Vec3(2.5, 0.0, 0.3);  // beyond the reach bound
  EXPECT_GT(far.position_m.norm(), k.reach_bound_m());
  EXPECT_EQ(k.inverse(far, test::ur5_down_pose(), out), KinematicsStatus::kUnreachable);
  // Inside the loose reach bound but beyond the stretched arm: the search finds no solution.
  TaskPose beyond;
  beyond.position_m = Vec3(1.1, 0.0, 0.1);
  ASSERT_LT(beyond.position_m.norm(), k.reach_bound_m());
  EXPECT_EQ(k.inverse(beyond, test::ur5_down_pose(), out), KinematicsStatus::kUnreachable);
  EXPECT_EQ(out, JointVector::Constant(6, 7.0));
}

TEST(SerialKinematics, NonFiniteInputIsAValue) {
  SerialKinematics k(ur5_yaml(), ur5_kinematics_config(6));
  JointVector q = test::ur5_down_pose();
  q[2] = std::numeric_limits<double>::quiet_NaN();
  TaskPose p;
  TaskJacobian j;
  TaskVector a;
  EXPECT_EQ(k.forward(q, p), KinematicsStatus::kNonFinite);
  EXPECT_EQ(k.jacobian(q, j), KinematicsStatus::kNonFinite);
  EXPECT_EQ(k.jacobian_dot_times_qdot(test::ur5_down_pose(), q, a), KinematicsStatus::kNonFinite);
  EXPECT_TRUE(k.singularity(q).singular);
  JointVector out;
  EXPECT_EQ(k.inverse(p, q, out), KinematicsStatus::kNonFinite);
}

TEST(SerialKinematics, StretchedElbowIsSingularAndTheWorkingPoseIsNot) {
  SerialKinematics k(ur5_yaml(), ur5_kinematics_config(6));
  const SingularityMeasure working = k.singularity(test::ur5_down_pose());
  EXPECT_FALSE(working.singular);
  EXPECT_GT(working.inverse_condition, 0.05);
  JointVector stretched = test::ur5_down_pose();
  stretched[2] = 0.0;  // upper arm and forearm in line: the elbow singularity
  const SingularityMeasure s = k.singularity(stretched);
  EXPECT_TRUE(s.singular);
  EXPECT_LT(s.inverse_condition, 1e-6);
  // Near it the measure falls off continuously.
  stretched[2] = 0.05;
  const double near = k.singularity(stretched).inverse_condition;
  EXPECT_GT(near, s.inverse_condition);
  EXPECT_LT(near, working.inverse_condition);
}

TEST(SerialKinematics, PlanarArmWithASpatialTaskIsSingularEverywhere) {
  SerialKinematicsConfig c;
  c.task_dim = 3;
  SerialKinematics k(test::two_link_chain(), c);
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 5; ++trial) EXPECT_TRUE(k.singularity(test::random_vector(rng, 2, 3.0)).singular);
}

TEST(SerialKinematics, BadConfigurationIsRefusedNamingTheField) {
  const auto refuses = [](SerialKinematicsConfig c, const char* what) {
    try {
      SerialKinematics k(ur5_yaml(), c);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  SerialKinematicsConfig c = ur5_kinematics_config(6);
  c.task_dim = 4;
  refuses(c, "task_dim");
  c = ur5_kinematics_config(6);
  c.lower_limit[1] = 1.0;
  c.upper_limit[1] = 0.5;
  refuses(c, "lower limit");
  c = ur5_kinematics_config(6);
  c.upper_limit.resize(5);
  refuses(c, "one entry per joint");
  c = ur5_kinematics_config(6);
  c.max_iterations = 0;
  refuses(c, "max_iterations");
  c = ur5_kinematics_config(6);
  c.position_tolerance_m = std::numeric_limits<double>::quiet_NaN();
  refuses(c, "position_tolerance_m");
}

}  // namespace
}  // namespace motion::control
