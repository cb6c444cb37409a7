#pragma once

#include <Eigen/Core>

#include "control/compliant/compliant_cell.hpp"
#include "control/compliant/compliant_chain_plant.hpp"
#include "control/compliant/compliant_sensor.hpp"
#include "control/compliant/servo_model.hpp"
#include "control/kinematics/serial_kinematics.hpp"

namespace motion::control {

struct CompliantChainRobotParams {
  explicit CompliantChainRobotParams(const ChainModel& arm) : chain(arm) {}
  ChainModel chain;                     ///< the arm (with its rotors' reflected inertia)
  JointFriction friction;
  Eigen::Isometry3d mount_frame = Eigen::Isometry3d::Identity();  ///< the mount's frame in the last link
  CompliantMountParams mount;
  ServoParams servo;                    ///< one axis per joint (rad, N m)
  CompliantSensorParams sensor;
  int substeps = 4;                     ///< RK4 steps per servo tick, ≥ 1
};

/// The simulated robot cell on a serial chain: the chain's joints under the standard robot
/// controller, the compliant sensor at its flange carrying the tool, optionally a stiff object.
/// The sensor measures in its own (the flange's) axes; the cell reports its displacement in
/// the base frame, turned through the rotation the encoders' forward kinematics give — as a
/// robot controller has to. x_a is the virtual TCP from the quantised encoders through forward
/// kinematics; cycle_tcp() reaches a virtual TCP by inverse kinematics with the tool's
/// orientation at the last reset held.
class CompliantChainRobot final : public CompliantCell {
 public:
  /// `contact` may be null (free space) and must outlive the robot. Throws
  /// std::invalid_argument for invalid parameters.
  CompliantChainRobot(const CompliantChainRobotParams& params, const ContactPlane* contact = nullptr);

  Eigen::Index axes() const noexcept override { return plant_.dof(); }
  double period_s() const noexcept override { return params_.servo.interface_period_s; }
  void reset(const JointVector& q, std::uint64_t seed) noexcept override;
  RobotReading read() noexcept override;
  void cycle(const JointVector& q_c) noexcept override;
  void hold() noexcept override { cycle(rest_); }
  /// Holds the last command when the inverse kinematics find no joint position.
  void cycle_tcp(const Vec3& x_m) noexcept override;
  /// `offset` in base axes at the encoders' current pose, turned into the sensor's axes.
  void tare(const Vec6& offset) noexcept override;
  Vec3 tcp_position() noexcept override { return plant_.mount().tcp_position(plant_.tool()); }

  /// The joint path that carries the virtual TCP along `x_m` (3×N, base frame) with the
  /// orientation at the last reset, each sample's inverse seeded by the previous one from the
  /// rest pose. Set-up code; throws std::runtime_error naming the sample it cannot reach.
  Eigen::MatrixXd joint_path(const Eigen::MatrixXd& x_m);
  /// The virtual TCP's pose at joint position q. RT-safe.
  TaskPose virtual_tcp_pose(const JointVector& q) noexcept;

  CompliantSensor& sensor() noexcept { return sensor_; }
  CompliantChainPlant& plant() noexcept { return plant_; }
  const CompliantChainRobotParams& params() const noexcept { return params_; }

 private:
  CompliantChainRobotParams params_;
  CompliantChainPlant plant_;
  StandardServo servo_;
  CompliantSensor sensor_;
  SerialKinematics kinematics_;  // the controller's: the virtual TCP from the encoders
  Mat3 held_rotation_ = Mat3::Identity();
  Vec6 rest_displacement_ = Vec6::Zero();
  JointVector rest_, command_, force_, encoders_;
};

/// The sensor's 6-D displacement (translation; rotation vector) in the axes of `rotation`,
/// turned into the base frame. RT-safe.
Vec6 to_base_axes(const Mat3& rotation, const Vec6& s) noexcept;

}  // namespace motion::control
