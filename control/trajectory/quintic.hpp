#pragma once

#include "control/types.hpp"

namespace motion::control {

/// Rest-to-rest fifth-order polynomial from q0 to q1 over T seconds, per joint:
///   q(s) = q0 + D (10 s³ − 15 s⁴ + 6 s⁵), s = t / T,
/// with zero velocity and acceleration at both ends. Peaks: v = 15D/(8T), a = 10D/(√3 T²),
/// j = 60D/T³. Sampling is allocation-free and RT-safe; planning is too.
class QuinticTrajectory {
 public:
  /// Plans a move. `duration_s` > 0. RT-safe.
  void plan(const JointVector& q0, const JointVector& q1, double duration_s) noexcept;
  /// Holds `q` forever (a zero-length move).
  void hold(const JointVector& q) noexcept { plan(q, q, 1.0); }

  /// Reference at `t_s` seconds after the start; clamps to the end points outside [0, T]. RT-safe.
  void sample(double t_s, JointReference& out) const noexcept;

  double duration() const noexcept { return duration_; }
  const JointVector& start() const noexcept { return q0_; }
  const JointVector& goal() const noexcept { return q1_; }

  /// Shortest T for which the move stays within |v| ≤ v_max, |a| ≤ a_max, |j| ≤ j_max for
  /// every joint (a limit ≤ 0 is ignored). RT-safe.
  static double minimum_duration(const JointVector& q0, const JointVector& q1, const JointVector& v_max,
                                 const JointVector& a_max, const JointVector& j_max) noexcept;

 private:
  JointVector q0_, q1_;
  double duration_ = 1.0;
};

}  // namespace motion::control
