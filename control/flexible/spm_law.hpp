#pragma once

#include "control/flexible/flexible_controller.hpp"
#include "control/flexible/flexible_gains.hpp"

namespace motion::control {

/// Singular perturbation (composite) control, eq. (10)–(11):
///   slow  τ_s = (B(q) + J) v + c(q, q̇) + G(q),  v = q̈_d + Kd(q̇_d − q̇) + Kp(q_d − q)
///   fast  τ_f = Kpτ(z̄ − τ_el) − Dτ τ̇_el,  τ = τ_s + τ_f.
/// The elastic-torque set-point is its slow-manifold value z̄ = τ_s − J v (on the slow manifold
/// J q̈ = τ − τ_el, so the link receives τ_s − J v); the study prints τ_s there, which leaves a
/// residual Kpτ J q̈_d that does not vanish as K → ∞. ε of eq. (10) is folded into Dτ.
/// Feeds back q, q̇, τ_el, τ̇_el. RT-safe update.
class SpmLaw final : public FlexibleController {
 public:
  SpmLaw(const ElasticArm& arm, const SpmGains& gains, const Vec2& torque_limit_nm) noexcept
      : FlexibleController(torque_limit_nm), arm_(arm), gains_(gains) {}
  const char* name() const noexcept override { return "spm"; }
  std::uint32_t needs() const noexcept override {
    return kLinkPosition | kLinkVelocity | kElasticTorque | kElasticTorqueRate;
  }
  LawStatus update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept override;

 private:
  ElasticArm arm_;
  SpmGains gains_;
};

}  // namespace motion::control
