// The benchmarks' peers do the same work as ours and get the same answer: the plain delta-3
// cycle (tools/bench/delta3_reference.hpp) gives the same angles, rates, Jacobian and torques
// as Delta3Kinematics + Delta3RigidModel, and Eigen's MINPACK port (tools/bench/hexa_minpack_fk.hpp)
// lands on the same hexa FK solution as HexaKinematics::forward from the same warm start.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "control/kinematics/delta3_kinematics.hpp"
#include "control/kinematics/hexa_kinematics.hpp"
#include "control/models/delta3_rigid_model.hpp"
#include "tools/bench/delta3_reference.hpp"
#include "tools/bench/hexa_minpack_fk.hpp"

namespace motion::control {
namespace {

/// Largest entry of |a − b| against the larger of the two's largest entries (at least 1).
double relative_gap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::fmax(1.0, std::fmax(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

TEST(BenchPeers, PlainDelta3CycleGivesTheSameAnglesJacobianAndTorques) {
  const Delta3Geometry g;
  const Delta3Inertia inertia;
  const Delta3RigidModel model(g, inertia);
  const bench::PlainDelta3 plain(g, inertia);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> xy(-0.15, 0.15), z(-0.75, -0.45), rate(-0.5, 0.5), accel(-5.0, 5.0);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 p(xy(rng), xy(rng), z(rng));
    const Vec3 pd(rate(rng), rate(rng), rate(rng)), pdd(accel(rng), accel(rng), accel(rng));
    Delta3Motion ours;
    if (model.kinematics().inverse_motion(p, pd, pdd, ours) != KinematicsStatus::kOk) continue;
    if (model.kinematics().singularity_measure(p, ours.theta) < 1e-2) continue;
    Vec3 tau;
    ASSERT_EQ(model.inverse_dynamics_task(ours, pdd, tau), KinematicsStatus::kOk);
    bench::PlainDelta3Cycle peer;
    ASSERT_TRUE(plain.cycle(p, pd, pdd, peer)) << p.transpose();
    const Mat3 j = ours.jx.inverse() * ours.jtheta.asDiagonal();
    EXPECT_LT(relative_gap(ours.theta, peer.theta), 1e-12) << p.transpose();
    EXPECT_LT(relative_gap(j, peer.jacobian), 1e-9) << p.transpose();
    EXPECT_LT(relative_gap(ours.theta_dot, peer.theta_dot), 1e-9) << p.transpose();
    EXPECT_LT(relative_gap(ours.theta_ddot, peer.theta_ddot), 1e-9) << p.transpose();
    EXPECT_LT(relative_gap(tau, peer.tau), 1e-9) << p.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(BenchPeers, PlainDelta3RefusesWhatIsOutOfReach) {
  const bench::PlainDelta3 plain(Delta3Geometry{}, Delta3Inertia{});
  bench::PlainDelta3Cycle peer;
  EXPECT_FALSE(plain.cycle(Eigen::Vector3d(0.0, 0.0, -5.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), peer));
}

TEST(BenchPeers, MinpackLandsOnTheSameHexaFkSolutionFromTheSameWarmStart) {
  HexaKinematics kin{HexaGeometry{}};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> off(-0.05, 0.05), ang(-0.15, 0.15), nudge(-0.005, 0.005);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    TaskPose target = kin.home();
    target.position_m += Vec3(off(rng), off(rng), off(rng));
    const Vec3 rv(ang(rng), ang(rng), ang(rng));
    target.rotation = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
    JointVector q;
    if (kin.inverse(target, JointVector::Zero(6), q) != KinematicsStatus::kOk || kin.singularity(q).singular) continue;
    // A warm start a control cycle away: the target nudged by a few millimetres and milliradians.
    TaskPose warm = target;
    warm.position_m += Vec3(nudge(rng), nudge(rng), nudge(rng));
    warm.rotation = warm.rotation * Eigen::AngleAxisd(nudge(rng), Vec3::UnitX()).toRotationMatrix();
    kin.set_warm_start(warm);
    TaskPose ours, peer = warm;
    ASSERT_EQ(kin.forward(q, ours), KinematicsStatus::kOk);
    ASSERT_TRUE(bench::minpack_hexa_fk(kin, q, peer));
    EXPECT_LT((ours.position_m - peer.position_m).norm(), 1e-9);
    EXPECT_LT((ours.rotation - peer.rotation).cwiseAbs().maxCoeff(), 1e-9);
    // And that solution is the pose the joints came from.
    EXPECT_LT((ours.position_m - target.position_m).norm(), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace motion::control
