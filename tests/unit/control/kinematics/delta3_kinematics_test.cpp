// Delta-3 kinematics: the closed forms against each other (IK∘FK, FK∘IK), against a second IK
// (circle–circle in the arm's plane) and a plain FK, and the velocity maps against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "control/kinematics/arm_angle.hpp"
#include "control/kinematics/delta3_kinematics.hpp"
#include "tools/bench/delta3_reference.hpp"

namespace motion::control {
namespace {

JointVector joints(double a, double b, double c) {
  JointVector q(3);
  q << a, b, c;
  return q;
}

TEST(Delta3Kinematics, FkOfIkIsTheIdentityOverAWorkspaceGrid) {
  Delta3Kinematics kin{Delta3Geometry{}};
  int checked = 0, points = 0;
  for (double x = -0.2; x <= 0.2 + 1e-9; x += 0.02) {
    for (double y = -0.2; y <= 0.2 + 1e-9; y += 0.02) {
      for (double z = -0.8; z <= -0.3 + 1e-9; z += 0.025) {
        ++points;
        const Vec3 p(x, y, z);
        Vec3 theta, back;
        if (kin.inverse_position(p, theta) != KinematicsStatus::kOk) continue;
        ASSERT_EQ(kin.forward_position(theta, back), KinematicsStatus::kOk) << p.transpose();
        EXPECT_LT((back - p).norm(), 1e-12) << p.transpose();
        ++checked;
      }
    }
  }
  // The grid spans more than the workspace; most of it must still be inside.
  EXPECT_GT(checked, points / 3);
}

TEST(Delta3Kinematics, IkOfFkIsTheIdentityOnTheElbowOutBranch) {
  Delta3Kinematics kin{Delta3Geometry{}};
  int checked = 0;
  for (double a = -1.4; a <= 1.1; a += 0.1) {
    for (double b = -1.4; b <= 1.1; b += 0.1) {
      for (double c = -1.4; c <= 1.1; c += 0.1) {
        const Vec3 theta(a, b, c);
        Vec3 p;
        if (kin.forward_position(theta, p) != KinematicsStatus::kOk) continue;
        Delta3Maps m;
        if (kin.maps(p, theta, Vec3::Zero(), m) != KinematicsStatus::kOk) continue;
        // wᵢ·tᵢ < 0 exactly on the '+' root (arm_angle.hpp); the other branch has its own IK.
        if (m.jtheta.maxCoeff() >= 0.0 || kin.singularity_measure(p, theta) < 1e-3) continue;
        Vec3 back;
        ASSERT_EQ(kin.inverse_position(p, back), KinematicsStatus::kOk) << theta.transpose();
        EXPECT_LT((back - theta).cwiseAbs().maxCoeff(), 1e-12) << theta.transpose();
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Delta3Kinematics, ClosedFormAgreesWithTheArmPlaneConstruction) {
  const Delta3Geometry g;
  Delta3Kinematics kin{g};
  // A second IK: two circles intersected in each arm's plane (the benchmarks' plain reference).
  const bench::PlainDelta3 plain(g, Delta3Inertia{});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> xy(-0.15, 0.15), z(-0.75, -0.4);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 p(xy(rng), xy(rng), z(rng));
    Vec3 theta;
    if (kin.inverse_position(p, theta) != KinematicsStatus::kOk) continue;
    for (int i = 0; i < 3; ++i) {
      double other = 0.0;
      ASSERT_TRUE(plain.arm_ik(i, p, other));
      EXPECT_NEAR(theta[i], other, 1e-12);
    }
    Eigen::VectorXd pv = p, tv = theta, back;
    ASSERT_TRUE(plain.fk(tv, back));
    EXPECT_LT((back - pv).norm(), 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Delta3Kinematics, TheElbowOutBranchHasTheElbowFartherFromTheAxis) {
  const Delta3Geometry g;
  Delta3Kinematics kin{g};
  const Vec3 p(0.03, -0.05, -0.6);
  for (int i = 0; i < 3; ++i) {
    const Vec3 d = p + (g.platform_radius_m - g.base_radius_m) * kin.radial(i);
    const ArmAngle arm = solve_arm_angle(d, kin.radial(i), g.upper_arm_m, g.forearm_m);
    ASSERT_EQ(arm.status, KinematicsStatus::kOk);
    // The other root: reflect θ about the direction β = atan2(B, A).
    const double beta = std::atan2(d.z(), d.dot(kin.radial(i)));
    const double other = 2.0 * beta - arm.theta_rad;
    const auto radial = [&](double t) { return kin.elbow(i, t).head<2>().norm(); };
    EXPECT_GT(radial(arm.theta_rad), radial(other));
    EXPECT_NEAR((kin.elbow(i, other) - (p + g.platform_radius_m * kin.radial(i))).norm(), g.forearm_m, 1e-12);
  }
}

TEST(Delta3Kinematics, JacobianMatchesFiniteDifferencesOfFk) {
  Delta3Kinematics kin{Delta3Geometry{}};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> angle(-1.0, 0.6);
  const double h = 1e-6;
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const JointVector q = joints(angle(rng), angle(rng), angle(rng));
    TaskJacobian j;
    if (kin.jacobian(q, j) != KinematicsStatus::kOk || kin.singularity(q).singular) continue;
    for (int c = 0; c < 3; ++c) {
      JointVector qp = q, qm = q;
      qp[c] += h;
      qm[c] -= h;
      TaskPose a, b;
      ASSERT_EQ(kin.forward(qp, a), KinematicsStatus::kOk);
      ASSERT_EQ(kin.forward(qm, b), KinematicsStatus::kOk);
      const Vec3 fd = (a.position_m - b.position_m) / (2.0 * h);
      EXPECT_LT((j.col(c) - fd).norm(), 1e-7 * (1.0 + fd.norm())) << "trial " << trial << " column " << c;
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(Delta3Kinematics, JdotQdotMatchesTheSecondDerivativeOfFk) {
  Delta3Kinematics kin{Delta3Geometry{}};
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> angle(-1.0, 0.6), rate(-3.0, 3.0);
  const double h = 1e-4;
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const JointVector q = joints(angle(rng), angle(rng), angle(rng));
    const JointVector qd = joints(rate(rng), rate(rng), rate(rng));
    if (kin.singularity(q).singular) continue;
    TaskVector bias;
    if (kin.jacobian_dot_times_qdot(q, qd, bias) != KinematicsStatus::kOk) continue;
    // Along θ(t) = θ + t θ̇ (θ̈ = 0), ẍ = J̇θ̇: the second central difference of FK.
    TaskPose a, b, c;
    if (kin.forward(q + h * qd, a) != KinematicsStatus::kOk || kin.forward(q - h * qd, c) != KinematicsStatus::kOk) {
      continue;
    }
    ASSERT_EQ(kin.forward(q, b), KinematicsStatus::kOk);
    const Vec3 fd = (a.position_m - 2.0 * b.position_m + c.position_m) / (h * h);
    EXPECT_LT((bias.head<3>() - fd).norm(), 1e-5 * (1.0 + fd.norm())) << "trial " << trial;
    // The full matrix J̇ agrees with the difference of J along the motion.
    TaskJacobian jp, jm;
    ASSERT_EQ(kin.jacobian(q + h * qd, jp), KinematicsStatus::kOk);
    ASSERT_EQ(kin.jacobian(q - h * qd, jm), KinematicsStatus::kOk);
    Delta3Maps m;
    ASSERT_EQ(kin.maps(b.position_m, q.head<3>(), qd.head<3>(), m), KinematicsStatus::kOk);
    const Mat3 jdot_fd = (jp - jm) / (2.0 * h);
    EXPECT_LT((m.jdot - jdot_fd).norm(), 1e-5 * (1.0 + jdot_fd.norm())) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(Delta3Kinematics, ApproachingTheBoundaryOfReachIsASerialSingularity) {
  // Joint limits opened, so that the end of the workspace is reach itself.
  Delta3Geometry wide;
  wide.joint_min_rad = -3.1;
  wide.joint_max_rad = 3.1;
  Delta3Kinematics kin{wide};
  // Outward along +x from the centre of the workspace: bisect for the last reachable point.
  const Vec3 centre(0.0, 0.0, -0.6), dir(1.0, 0.0, 0.0);
  double inside = 0.0, outside = 1.0;
  Vec3 theta;
  ASSERT_EQ(kin.inverse_position(centre, theta), KinematicsStatus::kOk);
  ASSERT_EQ(kin.inverse_position(centre + outside * dir, theta), KinematicsStatus::kUnreachable);
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (inside + outside);
    (kin.inverse_position(centre + mid * dir, theta) == KinematicsStatus::kOk ? inside : outside) = mid;
  }
  ASSERT_EQ(kin.inverse_position(centre + inside * dir, theta), KinematicsStatus::kOk);
  JointVector q(3);
  q = theta;
  const SingularityMeasure edge = kin.singularity(q);
  EXPECT_TRUE(edge.singular);
  EXPECT_LT(edge.inverse_condition, 1e-5);
  // Far from the boundary the measure is large.
  ASSERT_EQ(kin.inverse_position(centre, theta), KinematicsStatus::kOk);
  q = theta;
  EXPECT_FALSE(kin.singularity(q).singular);
  EXPECT_GT(kin.singularity(q).inverse_condition, 0.2);
}

TEST(Delta3Kinematics, TheEdgeOfAssemblyIsAParallelSingularity) {
  // Within its joint limits this robot always assembles (its forearm exceeds R_b + L_u − R_p);
  // with the arms folded inwards past the vertical the three forearm spheres stop meeting.
  // Just before, the platform lies in the plane of the sphere centres and the forearms with it.
  Delta3Geometry wide;
  wide.joint_min_rad = -3.1;
  wide.joint_max_rad = 3.1;
  Delta3Kinematics kin{wide};
  Vec3 home;
  ASSERT_EQ(kin.inverse_position(Vec3(0.0, 0.0, -0.6), home), KinematicsStatus::kOk);
  const Vec3 folded(2.2, -2.64, -2.74);
  Vec3 p;
  ASSERT_EQ(kin.forward_position(folded, p), KinematicsStatus::kUnreachable);
  double inside = 0.0, outside = 1.0;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (inside + outside);
    (kin.forward_position(home + mid * (folded - home), p) == KinematicsStatus::kOk ? inside : outside) = mid;
  }
  const Vec3 edge = home + inside * (folded - home);
  ASSERT_EQ(kin.forward_position(edge, p), KinematicsStatus::kOk);
  Delta3Maps m;
  const KinematicsStatus s = kin.maps(p, edge, Vec3::Zero(), m);
  EXPECT_TRUE(s == KinematicsStatus::kSingular || std::abs(m.det_normalized) < 1e-6) << m.det_normalized;
  JointVector q(3);
  q = edge;
  EXPECT_TRUE(kin.singularity(q).singular);
  EXPECT_LT(kin.singularity(q).inverse_condition, 1e-3);
  JointVector start(3);
  start = home;
  EXPECT_FALSE(kin.singularity(start).singular);
}

TEST(Delta3Kinematics, AnUnreachableTargetIsAnErrorNeverNaN) {
  Delta3Kinematics kin{Delta3Geometry{}};
  const JointVector seed = JointVector::Zero(3);
  JointVector q = joints(7.0, 7.0, 7.0);
  TaskPose far;
  far.position_m = Vec3(0.0, 0.0, -2.0);
  EXPECT_EQ(kin.inverse(far, seed, q), KinematicsStatus::kUnreachable);
  far.position_m = Vec3(0.9, 0.0, -0.3);
  EXPECT_EQ(kin.inverse(far, seed, q), KinematicsStatus::kUnreachable);
  far.position_m = Vec3(std::nan(""), 0.0, -0.5);
  EXPECT_EQ(kin.inverse(far, seed, q), KinematicsStatus::kNonFinite);
  EXPECT_EQ(q, joints(7.0, 7.0, 7.0)) << "q is written only on success";
  // Reachable, but only with the arms raised: outside a robot whose upper limit is 0.
  Delta3Geometry tight;
  tight.joint_max_rad = 0.0;
  Delta3Kinematics limited{tight};
  TaskPose high;
  high.position_m = Vec3(0.0, 0.0, -0.37);
  EXPECT_EQ(kin.inverse(high, seed, q), KinematicsStatus::kOk);
  EXPECT_GT(q.maxCoeff(), 0.0);
  EXPECT_EQ(limited.inverse(high, seed, q), KinematicsStatus::kOutsideLimits);
  // FK of joints that cannot assemble (arms folded inwards, beyond the limits).
  TaskPose out;
  EXPECT_EQ(kin.forward(joints(2.2, -2.64, -2.74), out), KinematicsStatus::kUnreachable);
}

TEST(Delta3Kinematics, OnePassInverseMotionAgreesWithTheJacobianRoute) {
  Delta3Kinematics kin{Delta3Geometry{}};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> xy(-0.12, 0.12), z(-0.72, -0.45), rate(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 p(xy(rng), xy(rng), z(rng)), pd(rate(rng), rate(rng), rate(rng)), pdd(5 * rate(rng), 5 * rate(rng), 5 * rate(rng));
    Delta3Motion m;
    if (kin.inverse_motion(p, pd, pdd, m) != KinematicsStatus::kOk) continue;
    JointVector q(3);
    q = m.theta;
    if (kin.singularity(q).singular) continue;
    // θ̇ = J⁻¹ ṗ and θ̈ = J⁻¹ (p̈ − J̇θ̇), through the interface.
    TaskJacobian j;
    ASSERT_EQ(kin.jacobian(q, j), KinematicsStatus::kOk);
    const Mat3 jm = j;
    const Vec3 qd = jm.partialPivLu().solve(pd);
    JointVector qdv(3);
    qdv = qd;
    TaskVector bias;
    ASSERT_EQ(kin.jacobian_dot_times_qdot(q, qdv, bias), KinematicsStatus::kOk);
    const Vec3 qdd = jm.partialPivLu().solve(pdd - Vec3(bias.head<3>()));
    EXPECT_LT((m.theta_dot - qd).norm(), 1e-10 * (1.0 + qd.norm()));
    EXPECT_LT((m.theta_ddot - qdd).norm(), 1e-9 * (1.0 + qdd.norm()));
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

TEST(Delta3Kinematics, ImpossibleGeometryIsRefusedWithItsReason) {
  Delta3Geometry g;
  g.forearm_m = 0.3;  // < R_b + L_u − R_p = 0.38
  try {
    Delta3Kinematics k{g};
    FAIL() << "accepted a forearm too short to assemble";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("forearm_m"), std::string::npos) << e.what();
  }
  g = Delta3Geometry{};
  g.upper_arm_m = -0.2;
  EXPECT_THROW(Delta3Kinematics{g}, std::invalid_argument);
  g = Delta3Geometry{};
  g.base_radius_m = std::nan("");
  EXPECT_THROW(Delta3Kinematics{g}, std::invalid_argument);
}

}  // namespace
}  // namespace motion::control
