#pragma once

#include "control/flexible/flexible_controller.hpp"
#include "control/flexible/flexible_gains.hpp"

namespace motion::control {

/// Simple gravity compensation (Tomei), eq. (13)–(14): a motor-side PD towards the motor
/// position that holds the link at q_d against gravity, plus that gravity torque:
///   τ = Kp(θ_d − θ) − Kd θ̇ + G(q_d),  θ_d = q_d + K⁻¹ G(q_d).
/// Feeds back θ, θ̇ only. RT-safe update.
class SgcLaw final : public FlexibleController {
 public:
  SgcLaw(const ElasticArm& arm, const MotorPdGains& gains, const Vec2& torque_limit_nm) noexcept
      : FlexibleController(torque_limit_nm), arm_(arm), gains_(gains) {}
  const char* name() const noexcept override { return "sgc"; }
  std::uint32_t needs() const noexcept override { return kMotorPosition | kMotorVelocity; }
  LawStatus update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept override;

 private:
  ElasticArm arm_;
  MotorPdGains gains_;
};

}  // namespace motion::control
