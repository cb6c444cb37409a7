#pragma once

#include "control/laws/controller.hpp"
#include "control/laws/friction_feedforward.hpp"
#include "control/laws/regressor.hpp"
#include "control/laws/sliding_reference.hpp"

namespace motion::control {

struct RobustCtcConfig {
  PassivityAxisGains axis[kMaxJoints];
  double rho = 1.0;        ///< ρ ≥ 0: bound on ‖π − π₀‖ the law is robust to (parameter units)
  double epsilon = 0.01;   ///< ε > 0: boundary layer on ‖Yᵀ r‖ against chattering
  JointVector torque_limit_nm;
  FrictionFeedforwardConfig friction;
};

/// Passivity-based robust computed torque (Spong's robust law in Slotine–Li form):
///   e = qd − q, r = ė + Λ e, v = q̇d + Λ e, a = q̈d + Λ ė, w = Y(q, q̇, v, a)ᵀ r,
///   δπ = ρ w / ‖w‖ if ‖w‖ > ε, else ρ w / ε,
///   τ = sat(τ₀ + Y (π₀ + δπ) + K r + τ̂f).
/// If ‖π − π₀‖ ≤ ρ the error is uniformly ultimately bounded, the bound shrinking with ε.
/// No integral or adaptive state: saturation cannot wind up.
class RobustCtcController final : public Controller {
 public:
  /// Throws std::invalid_argument for Λ ≤ 0, K ≤ 0, ρ < 0, ε ≤ 0, limits ≤ 0.
  /// `regressor` must outlive the law.
  RobustCtcController(Regressor& regressor, const RobustCtcConfig& config);

  Eigen::Index dof() const noexcept override { return n_; }
  void reset(const JointState&) noexcept override {}
  LawStatus update(const JointReference& reference, const JointState& state, double dt_s,
                   JointVector& tau_nm) noexcept override;

 private:
  Regressor& regressor_;
  Eigen::Index n_;
  RobustCtcConfig config_;
  ParamVector pi0_, w_;
  RegressorMatrix y_;
  JointVector known_, r_, v_, a_;
};

}  // namespace motion::control
