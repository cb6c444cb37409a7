#pragma once

#include "control/flexible/flexible_controller.hpp"
#include "control/flexible/flexible_gains.hpp"

namespace motion::control {

/// The rigid computed-torque baseline applied as if the joints were rigid: the rigid model with
/// rotors, τ = (B(x) + J) (q̈_d + Kd(q̇_d − ẋ) + Kp(q_d − x)) + c(x, ẋ) + G(x), where x is the
/// joint position the rigid controller reads. `Feedback::kLink` closes the loop on the link
/// (the controlled output, as a rigid design assumes it equals the drive side); `kMotor` on the
/// drive encoder. RT-safe update.
class RigidCtcLaw final : public FlexibleController {
 public:
  enum class Feedback { kLink, kMotor };
  RigidCtcLaw(const ElasticArm& arm, const RigidCtcGains& gains, const Vec2& torque_limit_nm,
              Feedback feedback = Feedback::kLink) noexcept
      : FlexibleController(torque_limit_nm), arm_(arm), gains_(gains), feedback_(feedback) {}
  const char* name() const noexcept override { return "rigid_ctc"; }
  std::uint32_t needs() const noexcept override {
    return feedback_ == Feedback::kLink ? (kLinkPosition | kLinkVelocity) : (kMotorPosition | kMotorVelocity);
  }
  LawStatus update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept override;

 private:
  ElasticArm arm_;
  RigidCtcGains gains_;
  Feedback feedback_;
};

}  // namespace motion::control
