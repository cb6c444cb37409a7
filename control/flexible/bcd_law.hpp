#pragma once

#include "control/flexible/flexible_controller.hpp"
#include "control/flexible/flexible_gains.hpp"

namespace motion::control {

/// Backstepping (Spong) on the chain e → ė → ë → e⁽³⁾ → e⁽⁴⁾ of the link error, the last step
/// reached through the motor torque: differentiating the link equation twice,
///   θ̈ = q̈ + K⁻¹(B q⁽⁴⁾ + 2Ḃ q⁽³⁾ + B̈ q̈ + c̈ + G̈),  τ = J θ̈ + τ_el.
/// Virtual controls α_i = α̇_{i−1} − c z_i − γ z_{i−1} with z_i = e⁽ⁱ⁻¹⁾ − α_{i−1}; the gains
/// are in BcdGains. Feeds back q, q̇, q̈, q⁽³⁾ and τ_el (the full state). RT-safe update.
class BcdLaw final : public FlexibleController {
 public:
  BcdLaw(const ElasticArm& arm, const BcdGains& gains, const Vec2& torque_limit_nm) noexcept
      : FlexibleController(torque_limit_nm), arm_(arm), gains_(gains) {}
  const char* name() const noexcept override { return "bcd"; }
  std::uint32_t needs() const noexcept override {
    return kLinkPosition | kLinkVelocity | kLinkAcceleration | kLinkJerk | kElasticTorque;
  }
  LawStatus update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept override;

 private:
  ElasticArm arm_;
  BcdGains gains_;
};

}  // namespace motion::control
