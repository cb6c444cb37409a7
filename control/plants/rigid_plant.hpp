#pragma once

#include <Eigen/Cholesky>

#include "control/models/dynamics_model.hpp"
#include "control/models/friction.hpp"
#include "control/plants/plant.hpp"

namespace motion::control {

/// A rigid chain simulated by RK4 on q̈ = M⁻¹ (τ − C q̇ − g − τf), the forward dynamics solved
/// with an LDLT of M (fixed capacity, no heap).
class RigidPlant final : public Plant {
 public:
  /// `model` must outlive the plant; the plant uses it exclusively (it owns its workspace).
  RigidPlant(DynamicsModel& model, const JointFriction& friction) noexcept;

  Eigen::Index dof() const noexcept override { return model_.dof(); }
  void reset(const JointVector& q, const JointVector& qd) noexcept override;
  void step(double dt_s, const JointVector& tau_nm) noexcept override;
  const JointVector& position() const noexcept override { return q_; }
  const JointVector& velocity() const noexcept override { return qd_; }
  double energy() noexcept override { return model_.energy(q_, qd_); }

  /// q̈ for a given state and torque (forward dynamics). RT-safe.
  void acceleration(const JointVector& q, const JointVector& qd, const JointVector& tau, JointVector& qdd) noexcept;

 private:
  DynamicsModel& model_;
  JointFriction friction_;
  JointVector q_, qd_;
  // RK4 stages and forward-dynamics workspace.
  JointVector k1q_, k1v_, k2q_, k2v_, k3q_, k3v_, k4q_, k4v_, qs_, vs_;
  JointVector bias_, fric_;
  JointMatrix m_, c_;
  Eigen::LDLT<JointMatrix> ldlt_;
};

}  // namespace motion::control
