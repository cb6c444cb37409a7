#pragma once

#include "control/types.hpp"

namespace motion::control {

/// Velocity from a position encoder by a backward difference through a first-order low-pass:
///   v_raw = (q_k − q_{k−1}) / T,   v_k = v_{k−1} + α (v_raw − v_{k−1}),  α = T / (T + 1/(2π fc)).
/// Cheap and model-free; quantisation noise passes through scaled by 1/T, the filter trades it
/// against lag. RT-safe after construction.
class FilteredDifference {
 public:
  /// Throws std::invalid_argument if cutoff_hz ≤ 0 or period_s ≤ 0.
  FilteredDifference(Eigen::Index dof, double cutoff_hz, double period_s);

  /// Starts from rest at q. RT-safe.
  void reset(const JointVector& q) noexcept;
  /// Feeds one encoder sample, taken one period after the previous. RT-safe.
  void update(const JointVector& q_measured) noexcept;
  const JointVector& velocity() const noexcept { return v_; }

 private:
  Eigen::Index n_;
  double period_;
  double alpha_;
  JointVector q_prev_, v_;
};

}  // namespace motion::control
