// The simulated bus as a drive would be seen on a real bus: CiA 402 sequencing, torque mode,
// encoder quantisation, brakes while disabled, coupled plant stepping under zero-order hold.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "control/kinematics/serial_kinematics.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/two_link_arm.hpp"
#include "control/models/two_link_chain.hpp"
#include "control/plants/chain_plant.hpp"
#include "control/plants/rigid_plant.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/sim/sim_bus.hpp"

namespace motion::drivers {
namespace {

class NullSink final : public EventSink {
 public:
  void post(rt::Severity, rt::EventCode, int, double, double, const std::uint8_t*, std::size_t) noexcept override {}
};

struct Fixture {
  control::TwoLinkArm model;
  std::unique_ptr<SimBus> bus;
  ProcessImage image;
  NullSink sink;
  rt::Nanos t = 0;
  Fixture() {
    SimBusParams p;
    p.axis_count = 2;
    p.axes[0].initial_position_rad = 0.3;
    p.axes[1].initial_position_rad = -0.2;
    bus = std::make_unique<SimBus>(p, std::make_unique<control::RigidPlant>(model, control::JointFriction{}));
    bus->activate();
    image.axis_count = 2;
    bus->receive(t, image, sink);
  }
  /// Sends the commands for this cycle, then reads the feedback of the next one (a drive's
  /// answer to a controlword shows one cycle later, as on a real bus).
  void cycle() {
    bus->transmit(t, image, sink);
    t += rt::kNanosPerMilli;
    bus->receive(t, image, sink);
  }
  cia402::DriveState state(std::size_t i) const { return cia402::decode_state(image.feedback[i].statusword); }
};

TEST(SimBus, EnablesThroughTheCia402SequenceInThreeSteps) {
  Fixture f;
  EXPECT_EQ(f.state(0), cia402::DriveState::kSwitchOnDisabled);
  const cia402::DriveState expected[] = {cia402::DriveState::kReadyToSwitchOn, cia402::DriveState::kSwitchedOn,
                                         cia402::DriveState::kOperationEnabled};
  for (auto want : expected) {
    for (std::size_t i = 0; i < 2; ++i) {
      f.image.command[i].controlword = cia402::next_controlword(f.state(i), cia402::Goal::kEnabled);
    }
    f.cycle();
    EXPECT_EQ(f.state(0), want);
    EXPECT_EQ(f.state(1), want);
  }
}

TEST(SimBus, DisabledAxesAreHeldByTheirBrakes) {
  Fixture f;
  for (int k = 0; k < 500; ++k) f.cycle();  // gravity acts, but the brakes hold
  EXPECT_NEAR(f.image.feedback[0].position_rad, 0.3, 2 * 2 * std::numbers::pi / 131072);
  EXPECT_NEAR(f.image.feedback[1].position_rad, -0.2, 2 * 2 * std::numbers::pi / 131072);
}

TEST(SimBus, EncoderQuantisesToWholeCounts) {
  Fixture f;
  f.cycle();
  const double count = 2 * std::numbers::pi / 131072;
  for (std::size_t i = 0; i < 2; ++i) {
    const double counts = f.image.feedback[i].position_rad / count;
    EXPECT_NEAR(counts, std::round(counts), 1e-6);
    EXPECT_LE(std::abs(f.image.feedback[i].position_rad - f.bus->plant().position()[static_cast<Eigen::Index>(i)]), count);
  }
}

TEST(SimBus, TorqueModeHoldingGravityKeepsTheArmStill) {
  Fixture f;
  control::JointVector q(2), g(2);
  q << 0.3, -0.2;
  f.model.gravity(q, g);
  // The holding torque is commanded before the brakes open, so the release is bumpless.
  f.image.command[0].target_torque_nm = g[0];
  f.image.command[1].target_torque_nm = g[1];
  for (int step = 0; step < 3; ++step) {
    for (std::size_t i = 0; i < 2; ++i) {
      f.image.command[i].controlword = cia402::next_controlword(f.state(i), cia402::Goal::kEnabled);
    }
    f.cycle();
  }
  ASSERT_EQ(f.state(0), cia402::DriveState::kOperationEnabled);
  for (int k = 0; k < 1000; ++k) {
    f.image.command[0].target_torque_nm = g[0];
    f.image.command[1].target_torque_nm = g[1];
    f.cycle();
  }
  // Exact gravity compensation from rest: an equilibrium, the arm does not move.
  EXPECT_NEAR(f.bus->plant().position()[0], 0.3, 1e-9);
  EXPECT_NEAR(f.bus->plant().position()[1], -0.2, 1e-9);
}

TEST(SimBus, TorqueIsClippedToTheDriveRating) {
  Fixture f;
  for (int step = 0; step < 3; ++step) {
    for (std::size_t i = 0; i < 2; ++i) {
      f.image.command[i].controlword = cia402::next_controlword(f.state(i), cia402::Goal::kEnabled);
    }
    f.cycle();
  }
  f.image.command[0].target_torque_nm = 1e6;
  f.image.command[1].target_torque_nm = std::numeric_limits<double>::quiet_NaN();
  f.cycle();
  f.cycle();
  EXPECT_EQ(f.image.feedback[0].torque_nm, 200.0);
  EXPECT_EQ(f.image.feedback[1].torque_nm, 0.0);  // a NaN is never applied
}

TEST(SimBus, InjectedFaultGoesThroughFaultReactionToFault) {
  Fixture f;
  f.cycle();
  f.bus->inject_drive_fault(1);
  f.cycle();
  EXPECT_EQ(f.state(1), cia402::DriveState::kFault);
  EXPECT_EQ(f.state(0), cia402::DriveState::kSwitchOnDisabled);
}


// The 2-link arm's tool (the end of link 2) pressed on a floor: the sensor in the image reads
// the floor's force, in the sensor's axes, as the statics of the pushing torque say.
TEST(SimBus, ForceSensorReadsTheContactWithItsEnvironment) {
  control::SerialKinematicsConfig kc;
  kc.task_dim = 3;
  kc.tool.translation() = control::Vec3(0.5, 0.0, 0.0);
  control::SerialKinematics tip(control::two_link_chain(), kc);
  control::JointVector q0(2);
  q0 << -0.4, 0.9;
  control::TaskPose start;
  tip.forward(q0, start);
  control::ContactPlaneParams floor;
  floor.point_m = start.position_m;  // touching, no force yet
  floor.normal = control::Vec3::UnitY();
  floor.stiffness_n_m = 2e4;
  floor.damping_n_s_m = 100.0;
  floor.friction_coefficient = 0.5;
  floor.friction_velocity_m_s = 0.05;
  control::Environment env;
  env.add(floor);
  auto plant = std::make_unique<control::ContactPlant>(
      std::make_unique<control::ChainPlant>(control::two_link_chain(), control::JointFriction{}),
      std::make_unique<control::SerialKinematics>(control::two_link_chain(), kc), env);
  control::ForceTorqueSensorParams sp;
  sp.force_bias_n = control::Vec3(0.5, -1.0, 0.2);
  SimForceSensor sensor{std::make_unique<control::ForceTorqueSensor>(sp, 1e-3), Eigen::Isometry3d::Identity()};
  SimBusParams p;
  p.axis_count = 2;
  p.axes[0].initial_position_rad = q0[0];
  p.axes[1].initial_position_rad = q0[1];
  SimBus bus(p, std::move(plant), std::move(sensor));
  bus.activate();
  ProcessImage image;
  NullSink sink;
  rt::Nanos t = 0;
  bus.receive(t, image, sink);
  EXPECT_TRUE(image.wrench.fresh);
  EXPECT_NEAR(image.wrench.force_n[0], sp.force_bias_n.x(), 1e-12);  // untared: the bias
  bus.tare_force_sensor();

  // Hold gravity and push down with 20 N: τ = g(q) − Jᵀ F, F = (0, 20, 0) the floor's reply.
  control::ChainDynamics dyn(control::two_link_chain());
  control::JointVector g(2), tau(2);
  control::TaskJacobian j;
  const control::Vec3 reply(0.0, 20.0, 0.0);
  for (int k = 0; k < 1500; ++k) {
    const control::JointVector& q = bus.plant().position();
    dyn.gravity(q, g);
    tip.jacobian(q, j);
    tau = g - j.transpose() * reply;
    for (std::size_t i = 0; i < 2; ++i) {
      image.command[i].mode = OperatingMode::kCyclicSyncTorque;
      image.command[i].target_torque_nm = tau[static_cast<Eigen::Index>(i)];
      image.command[i].controlword =
          cia402::next_controlword(cia402::decode_state(image.feedback[i].statusword), cia402::Goal::kEnabled);
    }
    bus.transmit(t, image, sink);
    t += rt::kNanosPerMilli;
    bus.receive(t, image, sink);
  }
  if (const control::EnvironmentContact* contact = bus.contact()) {
    EXPECT_TRUE(contact->in_contact());
    EXPECT_LT((contact->force_n - reply).norm(), 1e-3 * reply.norm());
  } else {
    FAIL() << "a bus with an environment reports its contact";
  }
  control::TaskPose now;
  tip.forward(bus.plant().position(), now);
  const control::Vec3 sensed(image.wrench.force_n[0], image.wrench.force_n[1], image.wrench.force_n[2]);
  EXPECT_LT((now.rotation * sensed - reply).norm(), 1e-3 * reply.norm());  // sensor axes → base
  EXPECT_EQ(image.wrench.sample_time_ns, t);
  EXPECT_FALSE(image.wrench.saturated);
}

}  // namespace
}  // namespace motion::drivers
