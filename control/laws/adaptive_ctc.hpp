#pragma once

#include "control/laws/controller.hpp"
#include "control/laws/friction_feedforward.hpp"
#include "control/laws/regressor.hpp"
#include "control/laws/robust_ctc.hpp"

namespace motion::control {

struct AdaptiveCtcConfig {
  PassivityAxisGains axis[kMaxJoints];
  /// Γ: adaptation gain per parameter, ≥ 0 (0 freezes that parameter). Sized to the regressor.
  ParamVector adaptation_gain;
  /// Optional box on the estimates (projection); both empty = unbounded, else sized to the regressor.
  ParamVector parameter_min;
  ParamVector parameter_max;
  JointVector torque_limit_nm;
  FrictionFeedforwardConfig friction;
};

/// Slotine–Li adaptive computed torque:
///   e = qd − q, r = ė + Λ e, v = q̇d + Λ e, a = q̈d + Λ ė,
///   τ = sat(τ₀ + Y(q, q̇, v, a) π̂ + K r + τ̂f),   dπ̂/dt = Γ Yᵀ r,
/// starting from the regressor's nominal π₀. V = ½ sᵀ M s + ½ π̃ᵀ Γ⁻¹ π̃ decreases (s = −r).
/// Anti-windup: a joint whose output is clipped and whose r pushes further into the clip does
/// not drive the adaptation in that cycle; estimates are projected onto the optional box.
class AdaptiveCtcController final : public Controller {
 public:
  /// Throws std::invalid_argument for Λ ≤ 0, K ≤ 0, Γ < 0 or mis-sized, bad box or limits.
  AdaptiveCtcController(Regressor& regressor, const AdaptiveCtcConfig& config);

  Eigen::Index dof() const noexcept override { return n_; }
  /// Restores π̂ = π₀. RT-safe.
  void reset(const JointState& state) noexcept override;
  LawStatus update(const JointReference& reference, const JointState& state, double dt_s,
                   JointVector& tau_nm) noexcept override;

  const ParamVector& estimate() const noexcept { return pi_; }

 private:
  Regressor& regressor_;
  Eigen::Index n_;
  AdaptiveCtcConfig config_;
  ParamVector pi0_, pi_, rate_;
  RegressorMatrix y_;
  JointVector known_, r_, v_, a_, r_adapt_;
};

}  // namespace motion::control
