// Zero heap use on the cycle's path: the pose-based force law with its windowed acceleration,
// the preview filter's window form, the servo model and the simulated cell (plant, contact,
// sensor), over many cycles.
#include <gtest/gtest.h>

#include "control/compliant/compliant_robot.hpp"
#include "control/compliant/compliant_scenario.hpp"
#include "control/compliant/pose_force_law.hpp"
#include "control/compliant/preview_filter.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::control {
namespace {

TEST(CompliantAllocation, ForceLawFilterServoAndCellNeverAllocateInTheCycle) {
  const CompliantScenario s = default_scenario();
  ContactPlaneParams table;
  table.point_m = Vec3(0.0, 0.0, start_tcp(s).z() - 0.002);
  table.stiffness_n_m = s.table_stiffness_n_m;
  table.damping_n_s_m = 500.0;
  table.friction_coefficient = 0.2;
  const ContactPlane plane(table);
  CompliantRobot robot(s.robot, &plane);
  robot.reset(s.start_flange_m, 1);
  PoseForceLawConfig c;
  c.period_s = robot.period_s();
  PoseForceLaw law(c);
  law.reset(robot.read().arm_m);
  PreviewFilter filter = PreviewFilter::identity(3, 0, 30);
  for (auto& k : filter.gain) k.setConstant(0.01);
  const Eigen::MatrixXd window = Eigen::MatrixXd::Random(3, 31);
  JointVector preview;
  preview.setZero(3);
  PoseForceLawOutput out;
  WindowedAcceleration acceleration(5, robot.period_s());
  acceleration.reset(robot.read().arm_m);
  std::uint64_t count = 0;
  {
    test::AllocTrapScope trap;
    for (int k = 0; k < 2000; ++k) {
      const RobotReading r = robot.read();
      law.update(r.arm_m, r.displacement, acceleration.update(r.arm_m), r.arm_m, Vec3(0.0, 0.0, 30.0), out);
      filter.apply_window(window, preview);
      robot.cycle(out.command_m - robot.tcp_offset());
    }
    count = test::alloc_trap_count();
  }
  EXPECT_EQ(count, 0u);
  EXPECT_TRUE(robot.read().in_contact);  // the run did reach the contact branch
}

}  // namespace
}  // namespace motion::control
