#pragma once

#include <Eigen/Cholesky>

#include "control/models/dynamics_model.hpp"
#include "control/models/friction.hpp"

namespace motion::control {

struct VelocityObserverConfig {
  double bandwidth_rad_s = 200.0;  ///< ωo > 0: poles of the error dynamics
  double damping_ratio = 1.0;      ///< ζo > 0
  bool use_model = true;           ///< predict with q̈ = M⁻¹(τ − C q̇ − g − τf); false = q̈ = 0
  JointFriction friction{};        ///< the friction the prediction subtracts
};

/// Model-based Luenberger observer of joint position and velocity. Each period it predicts
/// with the applied torque through the model's forward dynamics, then corrects with the
/// encoder's innovation ε = q_meas − q̂:
///   q̂ ← q̂ + T v̂ + ½T² q̈(q̂, v̂, τ) + l₁ ε,   v̂ ← v̂ + T q̈ + l₂ ε,
/// with l₁ = 2ζoωoT, l₂ = ωo²T (the discrete form of the poles s² + 2ζoωo s + ωo²).
/// The model carries the acceleration the difference quotient must otherwise infer from noise.
/// RT-safe after construction; `model` must outlive the observer.
class VelocityObserver {
 public:
  /// Throws std::invalid_argument for ωo ≤ 0, ζo ≤ 0, T ≤ 0, or ωo T ≥ 1 (too fast for the period).
  VelocityObserver(DynamicsModel& model, const VelocityObserverConfig& config, double period_s);

  void reset(const JointVector& q, const JointVector& qd) noexcept;
  /// One period: `tau_applied` is the torque held over the period that just ended. RT-safe.
  void update(const JointVector& q_measured, const JointVector& tau_applied) noexcept;

  const JointVector& position() const noexcept { return q_; }
  const JointVector& velocity() const noexcept { return v_; }

 private:
  DynamicsModel& model_;
  VelocityObserverConfig config_;
  Eigen::Index n_;
  double period_;
  double l1_, l2_;
  JointVector q_, v_, acc_, bias_, fric_, rhs_;
  JointMatrix m_, c_;
  Eigen::LLT<JointMatrix> llt_;
};

}  // namespace motion::control
