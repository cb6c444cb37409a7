// The UR5 cell as the outer controller sees it: the sensor's flange-axes reading turned into
// the base frame through the encoders' kinematics, x_a by forward kinematics, the virtual TCP
// reached by inverse kinematics with the orientation held, the gantry's sag at the aligned
// start, and no heap use in the cycle.
#include <gtest/gtest.h>

#include <string>

#include "control/compliant/compliant_chain_scenario.hpp"
#include "control/compliant/compliant_robot.hpp"
#include "control/compliant/compliant_scenario.hpp"
#include "control/io/urdf_loader.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::control {
namespace {

CompliantChainScenario scenario() { return chain_scenario(load_urdf(std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf")); }

/// A sensor that only quantises, far below the figures compared.
CompliantSensorParams exact_sensor() {
  CompliantSensorParams p;
  p.resolution_m = 1e-12;
  p.resolution_rad = 1e-12;
  p.noise_m = 0.0;
  p.noise_rad = 0.0;
  return p;
}

TEST(CompliantChainRobot, ReportsTheFlangeAxesReadingInTheBaseFrame) {
  CompliantChainScenario s = scenario();
  s.robot.sensor = exact_sensor();
  s.robot.servo.encoder_resolution_m = 1e-12;
  CompliantChainRobot robot(s.robot);
  JointVector q(6);
  q << 0.3, -1.1, 1.4, -1.9, -1.2, 0.4;  // the flange turned far from the base's axes
  robot.reset(q, 1);
  for (int k = 0; k < 25; ++k) robot.cycle(q);  // the tool swings a little: a general deflection
  const RobotReading r = robot.read();
  CompliantChainPlant& plant = robot.plant();
  const FlangeMotion flange = plant.flange();
  ASSERT_GT((flange.rotation - Mat3::Identity()).norm(), 0.5);
  // The translation: the TCP less x_a, both in the base frame; the rotation: the tool's
  // orientation relative to the flange, as a base-frame rotation vector.
  const Vec3 tcp = plant.mount().tcp_position(plant.tool());
  EXPECT_LT((r.displacement.head<3>() - (tcp - r.arm_m)).norm(), 1e-10);
  const Eigen::AngleAxisd relative(plant.tool().orientation * Eigen::Quaterniond(flange.rotation).conjugate());
  EXPECT_LT((r.displacement.tail<3>() - relative.angle() * relative.axis()).norm(), 1e-9);
  EXPECT_GT(r.displacement.tail<3>().norm(), 1e-3);  // the tool really is tilted
}

TEST(CompliantChainRobot, AtTheAlignedStartItSagsAsTheGantryCell) {
  // The start holds the mount's axes on the base's: the same mount hangs as on the gantry.
  CompliantChainScenario s = scenario();
  CompliantChainRobot chain(s.robot);
  chain.reset(s.start_q, 1);
  CompliantRobot gantry(default_scenario().robot);
  gantry.reset(s.start_mount_m, 1);
  const Vec6 chain_sag = to_base_axes(chain.plant().flange().rotation, chain.plant().sensor_displacement());
  EXPECT_LT((chain_sag - gantry.plant().displacement()).norm(), 1e-9);
  EXPECT_LT((chain.read().arm_m - start_tcp(s)).norm(), 1e-6);  // x_a from the quantised encoders
}

TEST(CompliantChainRobot, ReachesAVirtualTcpWithTheOrientationHeld) {
  // A step small enough for no drive to saturate: the servo's integrators settle the encoders
  // on the inverse kinematics' joints within a few encoder quanta at the arm's levers (< 1 m).
  CompliantChainScenario s = scenario();
  CompliantChainRobot robot(s.robot);
  robot.reset(s.start_q, 1);
  const Mat3 start = robot.virtual_tcp_pose(s.start_q).rotation;
  const Vec3 goal = start_tcp(s) + Vec3(0.0004, -0.0003, 0.0005);
  for (int k = 0; k < 750; ++k) robot.cycle_tcp(goal);  // 3 s
  const RobotReading r = robot.read();
  const double quanta = 10.0 * s.robot.servo.encoder_resolution_m;
  EXPECT_LT((r.arm_m - goal).norm(), quanta);
  const Eigen::AngleAxisd turned(robot.virtual_tcp_pose(r.joints).rotation * start.transpose());
  EXPECT_LT(turned.angle(), quanta);
}

TEST(CompliantChainRobot, CellNeverAllocatesInTheCycle) {
  CompliantChainScenario s = scenario();
  ContactPlaneParams table;
  table.point_m = Vec3(0.0, 0.0, start_tcp(s).z() - 0.002);
  table.stiffness_n_m = s.table_stiffness_n_m;
  table.damping_n_s_m = 500.0;
  const ContactPlane plane(table);
  CompliantChainRobot robot(s.robot, &plane);
  robot.reset(s.start_q, 1);
  const Vec3 pressed = start_tcp(s) - Vec3(0.0, 0.0, 0.004);
  std::uint64_t count = 0;
  {
    test::AllocTrapScope trap;
    for (int k = 0; k < 300; ++k) {
      const RobotReading r = robot.read();
      robot.cycle_tcp(r.arm_m + 0.1 * (pressed - r.arm_m));
    }
    count = test::alloc_trap_count();
  }
  EXPECT_EQ(count, 0u);
  EXPECT_TRUE(robot.read().in_contact);
}

}  // namespace
}  // namespace motion::control
