#pragma once

#include <array>

#include "control/kinematics/kinematics.hpp"

namespace motion::control {

struct ForceLoopConfig {
  double bandwidth_rad_s = 2.0;    ///< ωf > 0
  double offset_limit_m = 0.05;    ///< |Δ| bound, > 0
  double offset_rate_m_s = 0.01;   ///< |Δ̇| bound, > 0
};

/// The outer force loop of the impedance law, on the translation axes (x, y, z, base frame):
/// an integral controller that moves each force axis's reference by Δ so that the measured
/// contact force (the environment's force on the tool) settles at its target,
///   Δ̇ = (ωf / K_d)(F_ext − f_d),   x_ref ← x_ref + Δ.
/// Through the impedance's spring (F = K_d (x − x_ref − Δ) at rest) and a surface of stiffness
/// k_env, the closed loop is first order with rate ωf·k_env/(K_d + k_env) ≤ ωf: it cannot
/// overshoot as long as ωf stays well below the impedance's own natural frequency.
///
/// Anti-windup: |Δ| ≤ offset_limit_m, |Δ̇| ≤ offset_rate_m_s (which is also how fast the tool
/// approaches a surface it has not yet reached), and Δ holds while the law's torque is clipped.
/// An axis whose target is cleared returns its Δ to zero at the rate bound, so neither starting
/// nor stopping the loop moves the reference by a jump. RT-safe, allocation-free.
class ForceLoop {
 public:
  explicit ForceLoop(const ForceLoopConfig& config) noexcept : config_(config) { reset(); }

  void reset() noexcept;
  void set_target(Eigen::Index axis, double force_n) noexcept;
  void clear_target(Eigen::Index axis) noexcept;

  /// Advances Δ by one period. `wrench` is the measured F_ext (first three entries used),
  /// `stiffness` the impedance's current K_d per axis, `hold` true when the last output was
  /// clipped.
  void update(const TaskVector& wrench, const TaskVector& stiffness, bool hold, double dt_s) noexcept;

  bool active(Eigen::Index axis) const noexcept { return active_[axis]; }
  double target(Eigen::Index axis) const noexcept { return target_n_[axis]; }
  /// Δ and Δ̇ of the translation axes (m, m/s).
  const Vec3& offset() const noexcept { return offset_m_; }
  const Vec3& rate() const noexcept { return rate_m_s_; }

 private:
  ForceLoopConfig config_;
  std::array<bool, 3> active_{};
  Vec3 target_n_ = Vec3::Zero();
  Vec3 offset_m_ = Vec3::Zero();
  Vec3 rate_m_s_ = Vec3::Zero();
};

}  // namespace motion::control
