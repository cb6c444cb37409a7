#pragma once

#include <array>

#include "control/trajectory/limits.hpp"

namespace motion::control {

/// A rest-to-rest scalar profile s(t) from 0 to `distance`, as up to seven segments of constant
/// jerk (an acceleration step is a segment starting at a new acceleration). The engine under
/// the trapezoidal and S-curve generators. Planning and sampling are allocation-free and RT-safe.
class Profile1d {
 public:
  struct Sample {
    double p = 0.0, v = 0.0, a = 0.0, j = 0.0;
  };

  /// Trapezoidal velocity (infinite jerk): accelerate at a_max, cruise at v_max, decelerate.
  /// Falls back to a triangle when v_max is not reached. distance ≥ 0, limits > 0.
  PlanStatus plan_trapezoid(double distance, double v_max, double a_max) noexcept;
  /// Seven-segment jerk-limited S-curve (jerk ±j_max phases around constant-acceleration and
  /// cruise phases, any of which may vanish). distance ≥ 0, limits > 0.
  PlanStatus plan_scurve(double distance, double v_max, double a_max, double j_max) noexcept;

  /// Clamps t to [0, duration]. RT-safe.
  Sample sample(double t_s) const noexcept;
  double duration() const noexcept { return duration_; }
  double peak_velocity() const noexcept { return peak_v_; }
  double peak_acceleration() const noexcept { return peak_a_; }
  double peak_jerk() const noexcept { return peak_j_; }

 private:
  struct Segment {
    double t0 = 0.0, duration = 0.0, p0 = 0.0, v0 = 0.0, a0 = 0.0, j = 0.0;
  };
  /// Appends a segment starting at acceleration a0 with jerk j, continuing p and v.
  void push(double duration, double a0, double j) noexcept;

  std::array<Segment, 7> seg_{};
  int count_ = 0;
  double duration_ = 0.0;
  double distance_ = 0.0;
  double peak_v_ = 0.0, peak_a_ = 0.0, peak_j_ = 0.0;
};

}  // namespace motion::control
