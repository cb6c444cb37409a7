#pragma once

#include "control/flexible/flexible_controller.hpp"
#include "control/flexible/flexible_gains.hpp"

namespace motion::control {

/// Passivity-based tracking (Albu-Schäffer, Ott), eq. (18)–(20):
///   τ = J Jθ⁻¹ u + (I − J Jθ⁻¹) τ_el
///   u = Jθ θ̈_ref + K(θ_ref − q_d) − Kθ θ̃ − Dθ θ̃̇,  θ̃ = θ − θ_ref
///   θ_ref = q_d + K⁻¹(M(q) q̈_r + C(q, q̇) q̇_d + G(q)),  q̈_r = q̈_d − Kd ė − Kp e,  e = q − q_d.
/// The link-side correction in q̈_r closes the link loop; with C(q, q̇) q̇_d the link error obeys
/// M(ë + Kd ė + Kp e) + C ė + K e = K θ̃ and the motor error Jθ θ̃̈ + Dθ θ̃̇ + (Kθ + K) θ̃ = K e.
/// θ̇_ref, θ̈_ref use Ṁ, M̈, Ċ, C̈, Ġ, G̈, hence the link derivatives up to the third.
/// RT-safe update.
class PbaLaw final : public FlexibleController {
 public:
  PbaLaw(const ElasticArm& arm, const PbaGains& gains, const Vec2& torque_limit_nm) noexcept
      : FlexibleController(torque_limit_nm), arm_(arm), gains_(gains) {}
  const char* name() const noexcept override { return "pba"; }
  std::uint32_t needs() const noexcept override {
    return kMotorPosition | kMotorVelocity | kLinkPosition | kLinkVelocity | kLinkAcceleration | kLinkJerk |
           kElasticTorque;
  }
  LawStatus update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept override;

 private:
  ElasticArm arm_;
  PbaGains gains_;
};

}  // namespace motion::control
