#pragma once

#include <array>

#include "control/types.hpp"

namespace motion::control {

/// Velocity from position samples by a difference through a first-order low-pass, with the
/// step each sample brings: for a sample h seconds after the axis's previous one,
///   v_raw = (q − q_prev) / h,   v ← v + (1 − e^(−ωc h)) (v_raw − v),   ωc = 2π fc,
/// the low-pass solved exactly over h, so a late or missed sample is not read as a change of
/// speed. Cheap and model-free; encoder quantisation passes through scaled by 1/h, which the
/// filter trades against lag. Used by the axis group on the drives' own sample stamps and by
/// the offline studies on a fixed period. RT-safe after construction.
class FilteredDifference {
 public:
  /// `nominal_period_s` is the step of update(q). Throws std::invalid_argument if cutoff_hz ≤ 0
  /// or nominal_period_s ≤ 0, or dof is outside 1..kMaxJoints.
  FilteredDifference(Eigen::Index dof, double cutoff_hz, double nominal_period_s);

  /// Every axis at rest at q, its next sample differenced against q. RT-safe.
  void reset(const JointVector& q) noexcept;
  /// One sample of every axis, one nominal period after the previous. RT-safe.
  void update(const JointVector& q_measured) noexcept;
  /// One sample of `axis`, `h_s` after its previous one. The axis's first sample, or one with
  /// h_s ≤ 0 (no time has passed on the drive's clock), only becomes the reference for the
  /// next difference. RT-safe.
  void update(Eigen::Index axis, double q_measured, double h_s) noexcept;

  const JointVector& velocity() const noexcept { return v_; }
  double cutoff_rad_s() const noexcept { return omega_c_; }

 private:
  Eigen::Index n_;
  double omega_c_;
  double period_s_;
  JointVector q_prev_, v_;
  std::array<bool, kMaxJoints> primed_{};  ///< the axis has a previous sample to difference
};

}  // namespace motion::control
