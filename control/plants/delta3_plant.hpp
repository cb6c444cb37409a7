#pragma once

#include "control/models/delta3_rigid_model.hpp"
#include "control/models/delta3_robot.hpp"
#include "control/plants/plant.hpp"
#include "control/plants/rigid_plant.hpp"

namespace motion::control {

/// A simulated delta-3: RK4 of the rigid model (b) (control/models/delta3_rigid_model.hpp)
/// with joint friction, through RigidPlant, and the tool centre point by forward kinematics.
/// Allocation-free and RT-safe after construction.
class Delta3Plant final : public Plant {
 public:
  /// Throws std::invalid_argument for an impossible robot.
  explicit Delta3Plant(const Delta3Robot& robot);
  /// With each joint's own friction instead of the robot file's (motiond's simulated bus takes
  /// the axes' friction for every plant). Throws std::invalid_argument as above.
  Delta3Plant(const Delta3Robot& robot, const JointFriction& friction);
  Delta3Plant(const Delta3Plant&) = delete;
  Delta3Plant& operator=(const Delta3Plant&) = delete;

  Eigen::Index dof() const noexcept override { return 3; }
  void reset(const JointVector& q, const JointVector& qd) noexcept override { rigid_.reset(q, qd); }
  void step(double dt_s, const JointVector& tau_nm) noexcept override { rigid_.step(dt_s, tau_nm); }
  const JointVector& position() const noexcept override { return rigid_.position(); }
  const JointVector& velocity() const noexcept override { return rigid_.velocity(); }
  double energy() noexcept override { return rigid_.energy(); }

  /// Platform position (m) at the current joint position; kinematics status on failure. RT-safe.
  KinematicsStatus tcp_position(Vec3& p) const noexcept;
  const Delta3RigidModel& model() const noexcept { return model_; }

 private:
  Delta3RigidModel model_;
  RigidPlant rigid_;
};

}  // namespace motion::control
