// The compliant cell's bus as the cycle sees it: the displacement in the image, tared at rest;
// drives that take their CSP target only in Operation Enabled and hold where they were
// otherwise; the servo's delay between a target and the motion it makes.
#include <gtest/gtest.h>

#include <cmath>

#include "control/compliant/compliant_scenario.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/sim/compliant_cell_bus.hpp"

namespace motion::drivers {
namespace {

class NullSink final : public EventSink {
 public:
  void post(rt::Severity, rt::EventCode, int, double, double, const std::uint8_t*, std::size_t) noexcept override {}
};

struct Fixture {
  std::unique_ptr<CompliantCellBus> bus;
  ProcessImage image;
  NullSink sink;
  rt::Nanos t = 0;
  control::CompliantScenario cell = control::default_scenario();
  explicit Fixture(std::uint32_t tare = 50) {
    CompliantCellBusParams p;
    p.robot = cell.robot;
    p.initial_position_m = cell.start_flange_m;
    p.tare_samples = tare;
    bus = std::make_unique<CompliantCellBus>(p);
    bus->activate();
    for (std::size_t i = 0; i < 3; ++i) image.command[i].mode = OperatingMode::kCyclicSyncPosition;
    bus->receive(t, image, sink);
  }
  void cycle() {
    bus->transmit(t, image, sink);
    t += 4 * rt::kNanosPerMilli;
    bus->receive(t, image, sink);
  }
  void enable() {
    for (int k = 0; k < 3; ++k) {
      for (std::size_t i = 0; i < 3; ++i) {
        image.command[i].controlword =
            cia402::next_controlword(cia402::decode_state(image.feedback[i].statusword), cia402::Goal::kEnabled);
        image.command[i].target_position_rad = image.feedback[i].position_rad;
      }
      cycle();
    }
  }
  double z() const { return image.feedback[2].position_rad; }
};

TEST(CompliantCellBus, TheDisplacementIsInTheImageTaredAtRest) {
  Fixture f;
  ASSERT_TRUE(f.image.displacement.fresh);
  // At rest the tared reading is the sensor's noise and quantum around zero.
  const double bound = 5.0 * (f.cell.robot.sensor.noise_m + f.cell.robot.sensor.resolution_m);
  for (int k = 0; k < 20; ++k) {
    f.cycle();
    for (std::size_t j = 0; j < 3; ++j) EXPECT_LE(std::abs(f.image.displacement.s[j]), bound) << j;
  }
  // Untared, the tool's weight shows: it sags by m g / k along z (the distance convention: down is negative).
  Fixture untared(0);
  const double sag = f.cell.robot.mount.tool_mass_kg * f.cell.robot.gantry.gravity_m_s2 / f.cell.robot.mount.stiffness_n_m.z();
  EXPECT_NEAR(untared.image.displacement.s[2], -sag, 0.05 * sag + bound);
}

TEST(CompliantCellBus, DisabledDrivesHoldAndIgnoreTheirTargets) {
  Fixture f;
  const double z0 = f.z();
  for (std::size_t i = 0; i < 3; ++i) f.image.command[i].target_position_rad = f.image.feedback[i].position_rad + 0.05;
  for (int k = 0; k < 100; ++k) f.cycle();
  EXPECT_NEAR(f.z(), z0, 1e-6);
}

TEST(CompliantCellBus, AnEnabledDriveFollowsItsTargetAfterTheServoDelay) {
  Fixture f;
  f.enable();
  ASSERT_EQ(cia402::decode_state(f.image.feedback[2].statusword), cia402::DriveState::kOperationEnabled);
  const double z0 = f.z();
  f.image.command[2].target_position_rad = z0 + 1e-3;
  const int delay = f.cell.robot.servo.delay_cycles;
  for (int k = 0; k < delay; ++k) {
    f.cycle();
    EXPECT_NEAR(f.z(), z0, 1e-6) << k;  // the command is still in the interface's delay line
  }
  for (int k = 0; k < 200; ++k) f.cycle();
  EXPECT_NEAR(f.z(), z0 + 1e-3, 2e-6);  // the servo's integrator takes the step out
  // Disabled again, it holds where it is, whatever the target says.
  for (std::size_t i = 0; i < 3; ++i) f.image.command[i].controlword = cia402::controlword::kDisableVoltage;
  f.image.command[2].target_position_rad = z0 + 0.05;
  for (int k = 0; k < 100; ++k) f.cycle();
  EXPECT_NEAR(f.z(), z0 + 1e-3, 2e-6);
}

}  // namespace
}  // namespace motion::drivers
