// The elastic plant behind the simulated bus (`plant: flexible_2link`): the drives see the motor
// side, a braked arm hangs in its springs, and holding the elastic torque that gravity needs in
// torque mode keeps the arm still.
#include <gtest/gtest.h>

#include "control/flexible/flexible_plant.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/sim/sim_bus.hpp"

namespace motion::drivers {
namespace {

class NullSink final : public EventSink {
 public:
  void post(rt::Severity, rt::EventCode, int, double, double, const std::uint8_t*, std::size_t) noexcept override {}
};

TEST(FlexiblePlantOnSimBus, HoldingTheElasticTorqueKeepsTheArmStill) {
  SimBusParams p;
  p.axis_count = 2;
  p.axes[0].initial_position_rad = 0.3;
  p.axes[1].initial_position_rad = -0.2;
  control::ElasticArmParams arm;
  arm.k1 = arm.k2 = 1000.0;
  auto plant = std::make_unique<control::FlexibleTwoLinkPlant>(arm);
  const control::FlexibleTwoLinkPlant* fp = plant.get();
  SimBus bus(p, std::move(plant));
  bus.activate();
  ProcessImage image;
  image.axis_count = 2;
  NullSink sink;
  rt::Nanos t = 0;
  bus.receive(t, image, sink);
  // The encoders read the motor; the link hangs below it by K⁻¹G.
  EXPECT_NEAR(fp->motor_position()[0], 0.3, 1e-12);
  EXPECT_LT(fp->link_position()[0], 0.3);
  const control::Vec2 hold = fp->elastic_torque();
  auto cycle = [&]() {
    image.command[0].target_torque_nm = hold[0];
    image.command[1].target_torque_nm = hold[1];
    bus.transmit(t, image, sink);
    t += rt::kNanosPerMilli;
    bus.receive(t, image, sink);
  };
  for (int step = 0; step < 3; ++step) {
    for (std::size_t i = 0; i < 2; ++i) {
      image.command[i].controlword =
          cia402::next_controlword(cia402::decode_state(image.feedback[i].statusword), cia402::Goal::kEnabled);
    }
    cycle();
  }
  ASSERT_EQ(cia402::decode_state(image.feedback[0].statusword), cia402::DriveState::kOperationEnabled);
  const control::Vec2 q_link = fp->link_position();
  for (int k = 0; k < 1000; ++k) cycle();
  EXPECT_NEAR(fp->motor_position()[0], 0.3, 1e-9);
  EXPECT_NEAR(fp->motor_position()[1], -0.2, 1e-9);
  EXPECT_NEAR((fp->link_position() - q_link).norm(), 0.0, 1e-9);
  // What the drive reports is the (quantised) motor position.
  EXPECT_NEAR(image.feedback[0].position_rad, 0.3, 2.0 * 2.0 * 3.14159265358979 / p.axes[0].encoder_counts_per_rev);
}

}  // namespace
}  // namespace motion::drivers
