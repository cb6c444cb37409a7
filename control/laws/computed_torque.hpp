#pragma once

#include "control/laws/controller.hpp"
#include "control/laws/friction_feedforward.hpp"
#include "control/models/dynamics_model.hpp"

namespace motion::control {

/// Outer-loop gains of one axis from its closed-loop poles: Kp = ωn², Kd = 2 ζ ωn.
struct CtcAxisGains {
  double natural_frequency_rad_s = 20.0;  ///< ωn > 0
  double damping_ratio = 1.0;             ///< ζ > 0 (1 = critically damped)
};

struct CtcConfig {
  CtcAxisGains axis[kMaxJoints];
  /// Integral action in the outer loop: a gains Ki ∫e, the poles become those above times
  /// (s + ωn): Kp = (1 + 2ζ) ωn², Kd = (1 + 2ζ) ωn, Ki = ωn³. It takes what the model leaves
  /// out and does not vary (an unmodelled payload's gravity, a drive's bias). The integral
  /// stops while the output saturates (conditional integration) and restarts from zero at reset.
  bool integral = false;
  JointVector torque_limit_nm;  ///< symmetric output limit per joint, > 0
  FrictionFeedforwardConfig friction;
};

/// Computed-torque (inverse-dynamics) control:
///   a = q̈d + Kd ė + Kp e,   τ = sat(M̂(q) a + Ĉ(q, q̇) q̇ + ĝ(q) + τ̂f),
/// with the model's inverse dynamics (RNEA for chains). With an exact model each axis's error
/// obeys ë + 2ζωn ė + ωn² e = 0. Without the integral the law keeps no state, so saturation
/// cannot wind anything up; with it, a model inertia M̂ that is r times the true one leaves the
/// loop stable for r > 1 / (1 + 2ζ)² (Routh), its fastest pole near r (1 + 2ζ) ωn.
class ComputedTorqueController final : public Controller {
 public:
  /// Throws std::invalid_argument if ωn ≤ 0, ζ ≤ 0, a limit ≤ 0 or friction is invalid.
  /// `model` is the law's own (the plant's may differ) and must outlive it.
  ComputedTorqueController(DynamicsModel& model, const CtcConfig& config);

  Eigen::Index dof() const noexcept override { return n_; }
  void reset(const JointState&) noexcept override { integral_.setZero(); }
  LawStatus update(const JointReference& reference, const JointState& state, double dt_s,
                   JointVector& tau_nm) noexcept override;

  const JointVector& kp() const noexcept { return kp_; }
  const JointVector& kd() const noexcept { return kd_; }
  const JointVector& ki() const noexcept { return ki_; }  ///< zero without the integral

 private:
  DynamicsModel& model_;
  Eigen::Index n_;
  CtcConfig config_;
  JointVector kp_, kd_, ki_, a_, integral_;
};

}  // namespace motion::control
