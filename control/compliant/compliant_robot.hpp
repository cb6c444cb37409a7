#pragma once

#include "control/compliant/compliant_cell.hpp"
#include "control/compliant/compliant_gantry_plant.hpp"
#include "control/compliant/compliant_sensor.hpp"
#include "control/compliant/servo_model.hpp"

namespace motion::control {

struct CompliantRobotParams {
  GantryParams gantry;
  CompliantMountParams mount;
  ServoParams servo;
  CompliantSensorParams sensor;
  int substeps = 4;  ///< RK4 steps per servo tick, ≥ 1
};

/// The simulated robot cell on the gantry: a gantry whose servo level is the standard robot
/// controller, a compliant sensor at its flange carrying the tool, and optionally a stiff
/// object. x_a is the virtual TCP from the encoders, q + the tool's TCP offset.
class CompliantRobot final : public CompliantCell {
 public:
  /// `contact` may be null (free space) and must outlive the robot. Throws
  /// std::invalid_argument for invalid parameters.
  CompliantRobot(const CompliantRobotParams& params, const ContactPlane* contact = nullptr);

  /// At rest with the flange at `q_m`, the tool hanging in equilibrium, the servo holding the
  /// weight, the sensor's noise sequence restarted at `seed`. Set-up code, allocation-free.
  void reset(const JointVector& q_m, std::uint64_t seed) noexcept override;
  RobotReading read() noexcept override;
  void cycle(const JointVector& q_c) noexcept override;
  void hold() noexcept override { cycle(rest_); }
  void cycle_tcp(const Vec3& x_m) noexcept override { cycle(x_m - tcp_offset()); }
  /// The gantry's flange never rotates: the sensor's axes are the base's.
  void tare(const Vec6& offset) noexcept override { sensor_.tare(offset); }
  Vec3 tcp_position() noexcept override { return plant_.mount().tcp_position(plant_.tool()); }
  Eigen::Index axes() const noexcept override { return 3; }

  CompliantSensor& sensor() noexcept { return sensor_; }
  const CompliantGantryPlant& plant() const noexcept { return plant_; }
  const CompliantRobotParams& params() const noexcept { return params_; }
  double period_s() const noexcept override { return params_.servo.interface_period_s; }
  /// The fixed offset from the flange to the virtual TCP (x_a = q + offset).
  Vec3 tcp_offset() const noexcept { return params_.mount.tcp_m; }

 private:
  CompliantRobotParams params_;
  CompliantGantryPlant plant_;
  StandardServo servo_;
  CompliantSensor sensor_;
  Vec6 rest_displacement_ = Vec6::Zero();
  JointVector command_, force_, rest_;
};

}  // namespace motion::control
