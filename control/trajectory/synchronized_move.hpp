#pragma once

#include <cstdint>

#include "control/trajectory/profile_1d.hpp"

namespace motion::control {

enum class ProfileShape : std::uint8_t {
  kTrapezoid,  ///< velocity, acceleration limited
  kSCurve,     ///< velocity, acceleration and jerk limited (seven segments)
};

/// A multi-axis point-to-point move on which all axes start and arrive together: one scalar
/// profile s(t) ∈ [0, 1] drives every axis, q_i(t) = q0_i + D_i s(t), planned under the
/// tightest of the per-axis limits scaled by 1/|D_i|. Every axis then respects its own limits,
/// the slowest axis sets the duration, and the path is a straight line in joint space.
/// Planning validates everything before anything moves; planning and sampling are RT-safe.
class SynchronizedMove {
 public:
  PlanStatus plan(ProfileShape shape, const JointVector& q0, const JointVector& q1, const JointLimits& limits) noexcept;
  /// Reference at t seconds after the start (held at the goal after the end). RT-safe.
  void sample(double t_s, JointReference& out) const noexcept;
  /// Jerk at t (for checks). RT-safe.
  void sample_jerk(double t_s, JointVector& jerk) const noexcept;
  double duration() const noexcept { return profile_.duration(); }

 private:
  Profile1d profile_;
  JointVector q0_, delta_;
};

/// A trapezoidal-velocity synchronized move.
class TrapezoidalTrajectory {
 public:
  PlanStatus plan(const JointVector& q0, const JointVector& q1, const JointLimits& limits) noexcept {
    return move_.plan(ProfileShape::kTrapezoid, q0, q1, limits);
  }
  void sample(double t_s, JointReference& out) const noexcept { move_.sample(t_s, out); }
  double duration() const noexcept { return move_.duration(); }

 private:
  SynchronizedMove move_;
};

/// A jerk-limited seven-segment S-curve synchronized move.
class SCurveTrajectory {
 public:
  PlanStatus plan(const JointVector& q0, const JointVector& q1, const JointLimits& limits) noexcept {
    return move_.plan(ProfileShape::kSCurve, q0, q1, limits);
  }
  void sample(double t_s, JointReference& out) const noexcept { move_.sample(t_s, out); }
  void sample_jerk(double t_s, JointVector& jerk) const noexcept { move_.sample_jerk(t_s, jerk); }
  double duration() const noexcept { return move_.duration(); }

 private:
  SynchronizedMove move_;
};

}  // namespace motion::control
