#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "control/compliant/compliant_robot.hpp"
#include "control/environment/contact_plane.hpp"
#include "drivers/bus.hpp"
#include "drivers/cia402/device_state_machine.hpp"

namespace motion::drivers {

struct CompliantCellBusParams {
  std::string name = "sim0";
  rt::Nanos period_ns = 4 * rt::kNanosPerMilli;  ///< the cell's command interface period
  control::CompliantRobotParams robot;           ///< its servo's interface period is period_ns
  control::Vec3 initial_position_m = control::Vec3::Zero();  ///< the flange (the axes) at activation
  std::optional<control::ContactPlaneParams> plane;          ///< the object the tool may touch
  std::uint32_t tare_samples = 50;  ///< at activation the mean of this many readings at rest is the sensor's zero
  std::uint64_t seed = 1;           ///< the sensor's noise sequence
};

/// The compliant-sensor cell on a simulated bus: a 3-axis gantry whose drives are position
/// controlled — each drive is the cell's standard servo (control/compliant/servo_model.hpp:
/// delay, interpolation, a P position loop around a PI velocity loop), as an industrial
/// controller's is — with the 6-D compliant mount and its tool at the flange, and optionally a
/// contact plane at the tool centre point. receive(t_k) runs the cell up to t_k under the
/// commands held since the last transmit, then reports each axis's position (the servo's
/// encoder) and the compliant sensor's displacement s_a (quantised, noisy, tared) into
/// image.displacement. A drive in Operation Enabled takes its CSP target; one that is not holds
/// its axis where it left Operation Enabled (the servo holds, as a brake would).
class CompliantCellBus final : public Bus {
 public:
  /// Throws std::invalid_argument for invalid cell parameters.
  explicit CompliantCellBus(const CompliantCellBusParams& params);

  const std::string& name() const noexcept override { return params_.name; }
  std::size_t axis_count() const noexcept override { return 3; }
  void activate() override;
  void deactivate() noexcept override {}
  BusStatus receive(rt::Nanos t_k, ProcessImage& image, EventSink& events) noexcept override;
  BusStatus transmit(rt::Nanos t_k, const ProcessImage& image, EventSink& events) noexcept override;

  /// The reading of the last receive, with the simulation's truth (for tests, never control).
  const control::RobotReading& reading() const noexcept { return reading_; }
  const control::CompliantRobot& robot() const noexcept { return *robot_; }

 private:
  CompliantCellBusParams params_;
  std::unique_ptr<control::ContactPlane> plane_;  // outlives robot_
  std::unique_ptr<control::CompliantRobot> robot_;
  std::array<cia402::DeviceStateMachine, 3> drives_{};
  std::array<OperatingMode, 3> mode_{};
  control::Vec3 command_ = control::Vec3::Zero();  ///< the servo's command, held between transmits
  control::Vec3 last_position_ = control::Vec3::Zero();
  std::array<bool, 3> enabled_{};
  control::RobotReading reading_;
  rt::Nanos last_t_ = 0;
  bool started_ = false;
};

}  // namespace motion::drivers
