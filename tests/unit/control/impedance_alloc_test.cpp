// The allocation trap around everything the interaction cycle calls.
#include <gtest/gtest.h>

#include <random>

#include "chain_fixtures.hpp"
#include "control/environment/force_torque_sensor.hpp"
#include "control/environment/wrench.hpp"
#include "control/plants/chain_plant.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/sim/sim_bus.hpp"
#include "impedance_harness.hpp"
#include "tests/support/alloc_trap.hpp"
#include "ur5_fixture.hpp"

namespace motion::control {
namespace {

constexpr int kCycles = 1000;

TEST(ImpedanceZeroAllocation, TheTrapSeesAHeapAllocation) {
  std::uint64_t counted = 0;
  {
    motion::test::AllocTrapScope trap;
    std::vector<double> heap(64, 1.0);
    EXPECT_EQ(heap[3], 1.0);
    counted = motion::test::alloc_trap_count();
  }
  EXPECT_GT(counted, 0U);
}

TEST(ImpedanceZeroAllocation, SerialKinematicsInEveryMethod) {
  SerialKinematics k(test::ur5_yaml(), test::ur5_kinematics_config(6));
  std::mt19937_64 rng(1);
  const JointVector q = test::ur5_down_pose(), qd = test::random_vector(rng, 6, 1.0);
  TaskPose pose, target;
  k.forward(q + test::random_vector(rng, 6, 0.1), target);
  TaskJacobian j;
  TaskVector a;
  JointVector out;
  double sink = 0.0;
  motion::test::AllocTrapScope trap;
  for (int c = 0; c < 50; ++c) {
    k.forward(q, pose);
    k.jacobian(q, j);
    k.jacobian_dot_times_qdot(q, qd, a);
    sink += k.singularity(q).inverse_condition;
    k.inverse(target, q, out);
    TaskPose far;
    far.position_m = Vec3(1.1, 0.0, 0.1);  // the failing path too
    k.inverse(far, q, out);
  }
  EXPECT_EQ(trap.count_at_end(), 0U);
  (void)sink;
}

TEST(ImpedanceZeroAllocation, LawPlantEnvironmentAndSensorInTheCycle) {
  for (WrenchSource source : {WrenchSource::kMeasured, WrenchSource::kUnmeasured}) {
    test::ArmLoop probe(test::ur5_impedance(0.7, source), 6, {}, test::ur5_down_pose(), JointVector::Zero(6));
    const ContactPlaneParams table = test::table_below(probe.plant().tool_pose().position_m, 0.001);
    test::ArmLoop loop(test::ur5_impedance(0.7, source), 6, {table}, test::ur5_down_pose(), JointVector::Zero(6));
    loop.reference().pose.position_m.z() -= 0.005;
    ForceTorqueSensorParams sp;
    sp.force_noise_n = Vec3::Constant(0.2);
    ForceTorqueSensor sensor(sp, 1e-3);
    JointReference joint_ref;
    joint_ref.position = test::ur5_down_pose();
    joint_ref.velocity.setZero(6);
    joint_ref.acceleration.setZero(6);
    JointVector tau;
    TaskVector tool_wrench;
    motion::test::AllocTrapScope trap;
    for (int k = 0; k < kCycles; ++k) {
      loop.cycle();  // law (task form) + contact plant + environment
      loop.law().update(joint_ref, loop.state(), 1e-3, tau);  // joint form
      const Wrench w = wrench_in_frame(loop.plant().contact().force_n, loop.plant().tool_pose().position_m,
                                       Eigen::Isometry3d::Identity());
      const ForceTorqueReading& r = sensor.sample(w);
      tool_wrench_from_sensor(r.wrench, loop.plant().tool_pose(), Eigen::Isometry3d::Identity(), 6, tool_wrench);
      if (k == 100) loop.law().set_axis_gains(2, 2500.0, 120.0);
      if (k == 200 && source == WrenchSource::kMeasured) loop.law().set_force_target(2, 15.0, loop.state().position);
      if (k == 300) sensor.tare();
      if (k == 800) loop.law().clear_force_target(2);
    }
    EXPECT_EQ(trap.count_at_end(), 0U);
  }
}


class NullSink final : public drivers::EventSink {
 public:
  void post(rt::Severity, rt::EventCode, int, double, double, const std::uint8_t*, std::size_t) noexcept override {}
};

TEST(ImpedanceZeroAllocation, SimulatedBusWithEnvironmentAndForceSensor) {
  test::ArmLoop probe(test::ur5_impedance(), 6, {}, test::ur5_down_pose(), JointVector::Zero(6));
  Environment env;
  env.add(test::table_below(probe.plant().tool_pose().position_m, 0.0));
  auto plant = std::make_unique<ContactPlant>(std::make_unique<ChainPlant>(test::ur5_urdf(), JointFriction{}),
                                              std::make_unique<SerialKinematics>(test::ur5_urdf(), test::ur5_kinematics_config(6)),
                                              env);
  ForceTorqueSensorParams sp;
  sp.force_noise_n = Vec3::Constant(0.1);
  drivers::SimForceSensor sensor{std::make_unique<ForceTorqueSensor>(sp, 1e-3), test::ur5_flange().inverse() * test::ur5_tool()};
  drivers::SimBusParams p;
  p.axis_count = 6;
  for (std::size_t i = 0; i < 6; ++i) p.axes[i].initial_position_rad = test::ur5_down_pose()[static_cast<Eigen::Index>(i)];
  drivers::SimBus bus(p, std::move(plant), std::move(sensor));
  bus.activate();
  drivers::ProcessImage image;
  NullSink sink;
  rt::Nanos t = 0;
  bus.receive(t, image, sink);
  motion::test::AllocTrapScope trap;
  for (int k = 0; k < 200; ++k) {
    for (std::size_t i = 0; i < 6; ++i) {
      image.command[i].controlword =
          drivers::cia402::next_controlword(drivers::cia402::decode_state(image.feedback[i].statusword),
                                            drivers::cia402::Goal::kEnabled);
      image.command[i].target_torque_nm = -5.0;  // presses the tool onto the table
    }
    if (k == 20) bus.tare_force_sensor(50);
    bus.transmit(t, image, sink);
    t += rt::kNanosPerMilli;
    bus.receive(t, image, sink);
  }
  EXPECT_EQ(trap.count_at_end(), 0U);
  EXPECT_TRUE(image.wrench.fresh);
}

}  // namespace
}  // namespace motion::control
