#pragma once

#include <array>
#include <memory>
#include <string>

#include "control/environment/force_torque_sensor.hpp"
#include "control/plants/contact_plant.hpp"
#include "control/plants/plant.hpp"
#include "drivers/bus.hpp"
#include "drivers/cia402/device_state_machine.hpp"

namespace motion::drivers {

/// One simulated servo drive's properties.
struct SimAxisParams {
  std::string name;
  double encoder_counts_per_rev = 131072.0;  ///< 17-bit absolute encoder
  double rated_torque_nm = 200.0;            ///< the drive clips its torque here
  double position_kp = 2000.0;               ///< drive-internal CSP loop (N m / rad)
  double velocity_kd = 60.0;                 ///< drive-internal CSP/CSV velocity gain (N m s / rad)
  double quick_stop_damping = 40.0;          ///< N m s / rad braking in Quick Stop Active
  double quick_stop_done_velocity = 0.02;    ///< |v| below this ends the quick stop (rad/s)
  double initial_position_rad = 0.0;
};

struct SimBusParams {
  std::string name = "sim0";
  rt::Nanos period_ns = rt::kNanosPerMilli;
  int substeps = 10;  ///< RK4 steps per period
  std::array<SimAxisParams, kMaxAxes> axes{};
  std::size_t axis_count = 0;
};

/// A force/torque sensor on a simulated bus: between the flange and the tool of the bus's
/// ContactPlant, which tells it the contact force on the tool point. The sensor is built with
/// the bus period as its sample period (receive() samples it once per cycle).
struct SimForceSensor {
  std::unique_ptr<control::ForceTorqueSensor> sensor;
  Eigen::Isometry3d tool_in_sensor = Eigen::Isometry3d::Identity();  ///< the tool frame in the sensor's frame
  /// At activation the sensor tares over this many samples (an operator zeroing it before work,
  /// with the tool in free space); 0 leaves its bias in the readings.
  std::uint32_t tare_samples = 0;
};

/// A simulated bus: one plant for all its axes (they are coupled through M(q) and C(q, q̇)),
/// one CiA 402 drive per axis. receive(t_k) advances the plant to t_k under the torques held
/// since the last transmit (zero-order hold) and samples the encoders; transmit() applies the
/// controlwords and targets. A drive whose power stage is off holds its axis with a brake.
class SimBus final : public Bus {
 public:
  SimBus(const SimBusParams& params, std::unique_ptr<control::Plant> plant);
  /// A bus whose plant touches an environment, optionally with a force/torque sensor that
  /// receive() samples each cycle into image.wrench (sensor axes, about its origin).
  SimBus(const SimBusParams& params, std::unique_ptr<control::ContactPlant> plant, SimForceSensor sensor);

  const std::string& name() const noexcept override { return params_.name; }
  std::size_t axis_count() const noexcept override { return params_.axis_count; }
  void activate() override;
  void deactivate() noexcept override {}
  BusStatus receive(rt::Nanos t_k, ProcessImage& image, EventSink& events) noexcept override;
  BusStatus transmit(rt::Nanos t_k, const ProcessImage& image, EventSink& events) noexcept override;

  /// Test and soak hook: the drive of `axis` detects an internal fault now. RT-safe.
  void inject_drive_fault(std::size_t axis) noexcept;
  /// Fault-injection hooks for tests and the soak tool (docs/faults.md rows 5, 10, 11). RT-safe.
  /// A blocked axis is held by the mechanics (a collision, a seized gear) whatever the drive does.
  void set_blocked(std::size_t axis, bool blocked) noexcept;
  /// The next `cycles` feedback samples of `axis` are not fresh (lost TPDOs).
  void suppress_feedback(std::size_t axis, std::uint32_t cycles) noexcept;
  /// The next `cycles` feedback samples of `axis` read NaN (a broken encoder).
  void inject_nan_feedback(std::size_t axis, std::uint32_t cycles) noexcept;
  /// From now on `axis`'s encoder reads `offset_rad` more than the truth (a slipped encoder).
  void add_encoder_offset(std::size_t axis, double offset_rad) noexcept;
  const control::Plant& plant() const noexcept { return *plant_; }
  /// The contact on the tool (the simulation's truth), or nullptr without an environment.
  const control::EnvironmentContact* contact() const noexcept { return contact_ ? &contact_->contact() : nullptr; }
  /// The force/torque sensor's tare command: the mean of its next `samples` readings becomes
  /// their zero. RT-safe.
  void tare_force_sensor(std::uint32_t samples = 1) noexcept;

 private:
  double quantize(std::size_t axis, double position_rad) const noexcept;
  void advance_plant(double dt_s) noexcept;
  control::Wrench true_sensor_wrench() const noexcept;

  SimBusParams params_;
  std::unique_ptr<control::Plant> plant_;
  control::ContactPlant* contact_ = nullptr;  ///< plant_ itself when it has an environment
  SimForceSensor force_sensor_;
  std::array<cia402::DeviceStateMachine, kMaxAxes> drives_{};
  std::array<AxisCommand, kMaxAxes> held_{};     ///< targets held between transmits
  std::array<double, kMaxAxes> applied_nm_{};    ///< torque the drive applies (after its clip)
  std::array<double, kMaxAxes> last_counts_rad_{};
  std::array<double, kMaxAxes> brake_position_{};
  std::array<bool, kMaxAxes> braked_{};
  std::array<bool, kMaxAxes> blocked_{};
  std::array<std::uint32_t, kMaxAxes> suppress_cycles_{};
  std::array<std::uint32_t, kMaxAxes> nan_cycles_{};
  std::array<double, kMaxAxes> encoder_offset_rad_{};
  control::JointVector tau_;
  control::JointVector q_, qd_;
  rt::Nanos last_t_ = 0;
  bool started_ = false;
};

}  // namespace motion::drivers
