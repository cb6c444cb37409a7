#pragma once

#include "control/flexible/flexible_controller.hpp"
#include "control/flexible/flexible_gains.hpp"

namespace motion::control {

/// Exact gravity cancellation (De Luca–Flacco), eq. (15)–(17):
///   τ = τ_g + τ_0,  τ_g = G(q) + J K⁻¹ G̈(q),
///   τ_0 = Kp(q_d − θ + K⁻¹G(q)) − Kd(θ̇ − K⁻¹Ġ(q)).
/// A motor-side PD whose set-point moves with the gravity the link actually feels; needs θ, θ̇
/// and q, q̇, q̈ (for G, Ġ, G̈). RT-safe update.
class EgcLaw final : public FlexibleController {
 public:
  EgcLaw(const ElasticArm& arm, const MotorPdGains& gains, const Vec2& torque_limit_nm) noexcept
      : FlexibleController(torque_limit_nm), arm_(arm), gains_(gains) {}
  const char* name() const noexcept override { return "egc"; }
  std::uint32_t needs() const noexcept override {
    return kMotorPosition | kMotorVelocity | kLinkPosition | kLinkVelocity | kLinkAcceleration;
  }
  LawStatus update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept override;

 private:
  ElasticArm arm_;
  MotorPdGains gains_;
};

}  // namespace motion::control
