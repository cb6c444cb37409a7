#pragma once

#include "control/compliant/compliant_gantry_plant.hpp"
#include "control/compliant/compliant_sensor.hpp"
#include "control/compliant/servo_model.hpp"

namespace motion::control {

/// The simulated robot cell as an outer controller sees it through the command interface: a
/// gantry whose servo level is the standard robot controller, a compliant sensor at its flange
/// carrying the tool, and optionally a stiff object. Once per interface cycle it reports the
/// arm pose x_a (the virtual TCP from the encoders) and the sensed displacement s_a, then takes
/// one command q_c (axis positions) and runs the servo and the plant through the cycle.
struct RobotReading {
  Vec3 arm_m = Vec3::Zero();            ///< x_a: virtual TCP from the quantised encoders
  Vec6 displacement = Vec6::Zero();     ///< s_a as the sensor reports it (noisy, tared)
  // Truth, for judging a run (never for control):
  Vec6 true_displacement = Vec6::Zero();  ///< s_a minus its value at rest in free space
  Vec3 true_tcp_m = Vec3::Zero();         ///< the TCP minus its sag at rest in free space
  Vec3 contact_force_n = Vec3::Zero();    ///< on the tool, from the object
  bool in_contact = false;
};

struct CompliantRobotParams {
  GantryParams gantry;
  CompliantMountParams mount;
  ServoParams servo;
  CompliantSensorParams sensor;
  int substeps = 4;  ///< RK4 steps per servo tick, ≥ 1
};

class CompliantRobot {
 public:
  /// `contact` may be null (free space) and must outlive the robot. Throws
  /// std::invalid_argument for invalid parameters.
  CompliantRobot(const CompliantRobotParams& params, const ContactPlane* contact = nullptr);

  /// At rest with the flange at `q_m`, the tool hanging in equilibrium, the servo holding the
  /// weight, the sensor's noise sequence restarted at `seed`. Set-up code, allocation-free.
  void reset(const Vec3& q_m, std::uint64_t seed) noexcept;
  /// The reading at the start of the current interface cycle. RT-safe.
  RobotReading read() noexcept;
  /// Applies `q_c` and advances one interface period. RT-safe.
  void cycle(const Vec3& q_c) noexcept;

  CompliantSensor& sensor() noexcept { return sensor_; }
  const CompliantGantryPlant& plant() const noexcept { return plant_; }
  const CompliantRobotParams& params() const noexcept { return params_; }
  double period_s() const noexcept { return params_.servo.interface_period_s; }
  /// The fixed offset from the flange to the virtual TCP (x_a = q + offset).
  Vec3 tcp_offset() const noexcept { return params_.mount.tcp_m; }

 private:
  CompliantRobotParams params_;
  CompliantGantryPlant plant_;
  StandardServo servo_;
  CompliantSensor sensor_;
  Vec6 rest_displacement_ = Vec6::Zero();
  JointVector command_, force_;
};

}  // namespace motion::control
