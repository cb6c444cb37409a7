#pragma once

#include <cstdint>

#include "control/flexible/elastic_arm.hpp"
#include "control/laws/controller.hpp"

namespace motion::control {

/// Desired link motion up to the fourth derivative (rad, rad/s, rad/s², rad/s³, rad/s⁴).
struct FlexibleReference {
  Vec2 q = Vec2::Zero();
  Vec2 qd = Vec2::Zero();
  Vec2 qdd = Vec2::Zero();
  Vec2 q3 = Vec2::Zero();
  Vec2 q4 = Vec2::Zero();
};

/// What an elastic-joint law knows at one instant: motor side, link side with the derivatives
/// the model implies, and the elastic torque τ_el = K(θ − q) with its rate. Filled either from
/// the simulated truth or from sensors through an observer; a law reads only what needs() says.
struct FlexibleState {
  Vec2 theta = Vec2::Zero();      ///< motor position θ (rad)
  Vec2 theta_d = Vec2::Zero();    ///< motor velocity θ̇ (rad/s)
  Vec2 q = Vec2::Zero();          ///< link position (rad)
  Vec2 qd = Vec2::Zero();         ///< link velocity (rad/s)
  Vec2 qdd = Vec2::Zero();        ///< link acceleration (rad/s²)
  Vec2 q3 = Vec2::Zero();         ///< link jerk (rad/s³)
  Vec2 tau_el = Vec2::Zero();     ///< elastic torque (N m)
  Vec2 tau_el_d = Vec2::Zero();   ///< its rate (N m/s)
};

/// The quantities a law feeds back, as bits (for the sensor report and the observer).
enum FlexibleQuantity : std::uint32_t {
  kMotorPosition = 1u << 0,
  kMotorVelocity = 1u << 1,
  kLinkPosition = 1u << 2,
  kLinkVelocity = 1u << 3,
  kLinkAcceleration = 1u << 4,
  kLinkJerk = 1u << 5,
  kElasticTorque = 1u << 6,
  kElasticTorqueRate = 1u << 7,
};

/// An elastic-joint control law for the 2-link arm. update() is noexcept, allocation-free and
/// RT-safe; the result is clipped to the torque limit, and a non-finite input or output gives
/// zero torque with kNonFinite.
class FlexibleController {
 public:
  virtual ~FlexibleController() = default;
  virtual const char* name() const noexcept = 0;
  /// FlexibleQuantity bits this law reads from the state.
  virtual std::uint32_t needs() const noexcept = 0;
  /// Torque for this cycle (N m). RT-safe.
  virtual LawStatus update(const FlexibleReference& ref, const FlexibleState& state, Vec2& tau_nm) noexcept = 0;

  const Vec2& torque_limit() const noexcept { return limit_; }
  /// What the last update asked for before the clip (N m; zero after a non-finite result):
  /// the torque the law relies on, which the applied torque hides once it saturates.
  const Vec2& demanded() const noexcept { return demanded_; }

 protected:
  explicit FlexibleController(const Vec2& torque_limit_nm) noexcept : limit_(torque_limit_nm) {}
  /// Finite check and clip: the common tail of every update. RT-safe.
  LawStatus finish(Vec2& tau) noexcept {
    if (!tau.allFinite()) {
      tau.setZero();
      demanded_.setZero();
      return LawStatus::kNonFinite;
    }
    demanded_ = tau;
    bool clipped = false;
    for (int i = 0; i < 2; ++i) {
      if (tau[i] > limit_[i]) {
        tau[i] = limit_[i];
        clipped = true;
      } else if (tau[i] < -limit_[i]) {
        tau[i] = -limit_[i];
        clipped = true;
      }
    }
    return clipped ? LawStatus::kSaturated : LawStatus::kOk;
  }

 private:
  Vec2 limit_;
  Vec2 demanded_ = Vec2::Zero();
};

}  // namespace motion::control
