// The cycle-time calls of the task-space layer and the delta models, under the allocation trap.
#include <gtest/gtest.h>

#include "control/kinematics/delta3_kinematics.hpp"
#include "control/kinematics/hexa_kinematics.hpp"
#include "control/laws/adaptive_ctc.hpp"
#include "control/laws/computed_torque.hpp"
#include "control/laws/pid.hpp"
#include "control/laws/regressor.hpp"
#include "control/laws/robust_ctc.hpp"
#include "control/models/delta3_rigid_model.hpp"
#include "control/models/one_link_arms.hpp"
#include "control/plants/delta3_plant.hpp"
#include "control/trajectory/cartesian_trajectory.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::control {
namespace {

constexpr int kCycles = 2000;
constexpr double kPi = 3.14159265358979323846;

TEST(KinematicsZeroAllocation, TheTrapSeesAHeapAllocation) {
  std::uint64_t counted = 0;
  {
    motion::test::AllocTrapScope trap;
    Eigen::MatrixXd heap(8, 8);
    heap.setZero();
    EXPECT_EQ(heap(1, 1), 0.0);
    counted = motion::test::alloc_trap_count();
  }
  EXPECT_GT(counted, 0U);
}

TEST(KinematicsZeroAllocation, DeltaAndHexaKinematics) {
  Delta3Kinematics delta{Delta3Geometry{}};
  HexaKinematics hexa{HexaGeometry{}};
  TaskPose target;
  target.position_m = Vec3(0.02, -0.03, -0.6);
  JointVector q3(3), qd3 = JointVector::Constant(3, 0.4), q6(6), qd6 = JointVector::Constant(6, 0.3);
  ASSERT_EQ(delta.inverse(target, q3, q3), KinematicsStatus::kOk);
  ASSERT_EQ(hexa.inverse(hexa.home(), q6, q6), KinematicsStatus::kOk);
  TaskJacobian j;
  TaskVector b;
  TaskPose pose;
  double sink = 0.0;
  motion::test::AllocTrapScope trap;
  for (int k = 0; k < kCycles; ++k) {
    target.position_m.x() = 0.02 + 1e-5 * k;
    sink += static_cast<double>(delta.inverse(target, q3, q3));
    sink += static_cast<double>(delta.forward(q3, pose));
    sink += static_cast<double>(delta.jacobian(q3, j));
    sink += static_cast<double>(delta.jacobian_dot_times_qdot(q3, qd3, b));
    sink += delta.singularity(q3).inverse_condition;
    TaskPose h = hexa.home();
    h.position_m.y() += 1e-5 * k;
    sink += static_cast<double>(hexa.inverse(h, q6, q6));
    sink += static_cast<double>(hexa.forward(q6, pose));
    sink += static_cast<double>(hexa.jacobian(q6, j));
    sink += static_cast<double>(hexa.jacobian_dot_times_qdot(q6, qd6, b));
    sink += hexa.singularity(q6).inverse_condition;
  }
  EXPECT_EQ(trap.count_at_end(), 0U);
  (void)sink;
}

TEST(KinematicsZeroAllocation, DeltaModelsPlantAndEveryLawOnThem) {
  Delta3Robot robot;
  robot.joint_friction.viscous_nm_s = 0.1;
  Delta3RigidModel model(robot.geometry, robot.inertia);
  Delta3Plant plant(robot);
  const OneLinkArm arm{0.001452, 0.12, 0.11, 0.15};
  const OneLinkArm arms[3] = {arm, arm, arm};
  OneLinkArms simple(arms, 3, 9.81);

  const JointVector limit = JointVector::Constant(3, 3.0);
  CtcConfig ctc_config;
  ctc_config.torque_limit_nm = limit;
  ComputedTorqueController ctc(simple, ctc_config);
  PidConfig pid_config;
  pid_config.torque_limit_nm = limit;
  for (int i = 0; i < 3; ++i) pid_config.axis[i] = {0.5, 2.0, 0.02, 0.0, 0.0, 0.0};
  PidController pid(3, pid_config, &simple);
  ExtendedRegressorConfig rc;
  rc.coupling_source[0] = 2;
  ExtendedRegressor regressor(model, rc);
  RobustCtcConfig robust_config;
  robust_config.torque_limit_nm = limit;
  RobustCtcController robust(regressor, robust_config);
  AdaptiveCtcConfig adaptive_config;
  adaptive_config.torque_limit_nm = limit;
  adaptive_config.adaptation_gain = ParamVector::Constant(regressor.parameters(), 0.1);
  AdaptiveCtcController adaptive(regressor, adaptive_config);

  JointVector q(3), qd(3), qdd(3), tau(3), g(3), out(3);
  q << -0.6, -0.5, -0.55;
  qd << 0.3, -0.2, 0.1;
  qdd << 1.0, 2.0, -1.0;
  plant.reset(q, qd);
  JointMatrix m, c;
  JointReference ref;
  ref.position = q;
  ref.velocity = qd;
  ref.acceleration = qdd;
  const JointState state{q, qd};
  Vec3 tcp;
  double sink = 0.0;
  motion::test::AllocTrapScope trap;
  for (int k = 0; k < kCycles; ++k) {
    model.mass_matrix(q, m);
    model.coriolis_matrix(q, qd, c);
    model.gravity(q, g);
    model.inverse_dynamics(q, qd, qdd, tau);
    sink += model.energy(q, qd);
    simple.inverse_dynamics(q, qd, qdd, out);
    for (Controller* law : {static_cast<Controller*>(&ctc), static_cast<Controller*>(&pid),
                            static_cast<Controller*>(&robust), static_cast<Controller*>(&adaptive)}) {
      sink += static_cast<double>(law->update(ref, state, 1e-3, out));
    }
    plant.step(1e-4, tau);
    sink += static_cast<double>(plant.tcp_position(tcp));
  }
  EXPECT_EQ(trap.count_at_end(), 0U);
  (void)sink;
}

TEST(KinematicsZeroAllocation, CartesianTrajectoryCheckAndSample) {
  Delta3Kinematics delta{Delta3Geometry{}};
  const CartesianCurve circle =
      CartesianCurve::circle(Vec3(0.0, 0.0, -0.6), 0.1, Vec3(0.0, 0.0, -1.0), Vec3(0.0, 1.0, 0.0), 2.0 * kPi);
  ArcTimeLaw law;
  ASSERT_EQ(law.plan_constant_speed(circle.length_m(), 0.1), PlanStatus::kOk);
  CartesianTrajectory traj(delta, circle, law);
  HexaKinematics hexa{HexaGeometry{}};
  const CartesianCurve line = CartesianCurve::line(hexa.home().position_m, hexa.home().position_m + Vec3(0.03, 0.0, -0.02));
  ArcTimeLaw line_law;
  ASSERT_EQ(line_law.plan_scurve(line.length_m(), 0.1, 1.0, 20.0), PlanStatus::kOk);
  CartesianTrajectory hexa_traj(hexa, line, line_law);
  JointReference ref;
  ref.resize(6);
  double sink = 0.0;
  motion::test::AllocTrapScope trap;
  sink += static_cast<double>(traj.check(JointVector::Zero(3)).status);
  sink += static_cast<double>(hexa_traj.check(JointVector::Zero(6)).status);
  for (int k = 0; k < kCycles; ++k) {
    sink += static_cast<double>(traj.sample(1e-3 * k, ref));
    sink += static_cast<double>(hexa_traj.sample(1e-3 * k, ref));
  }
  EXPECT_EQ(trap.count_at_end(), 0U);
  EXPECT_TRUE(traj.accepted());
  EXPECT_TRUE(hexa_traj.accepted());
  (void)sink;
}

}  // namespace
}  // namespace motion::control
