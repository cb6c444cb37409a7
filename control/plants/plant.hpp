#pragma once

#include "control/types.hpp"

namespace motion::control {

/// A simulated machine stepped by the simulated bus. All methods are allocation-free and RT-safe.
class Plant {
 public:
  virtual ~Plant() = default;
  virtual Eigen::Index dof() const noexcept = 0;
  /// Sets the state: joint positions (rad) and velocities (rad/s), at rest if velocities are zero.
  virtual void reset(const JointVector& q, const JointVector& qd) noexcept = 0;
  /// Advances by dt with the drive torques held constant (zero-order hold).
  virtual void step(double dt_s, const JointVector& tau_nm) noexcept = 0;
  /// What the joint encoders see (the motor side where the joints are elastic).
  virtual const JointVector& position() const noexcept = 0;
  virtual const JointVector& velocity() const noexcept = 0;
  /// Mechanical energy, for conservation checks.
  virtual double energy() noexcept = 0;
};

}  // namespace motion::control
