#include "control/trajectory/profile_1d.hpp"

#include <algorithm>
#include <cmath>

namespace motion::control {
namespace {

bool positive(double x) noexcept { return std::isfinite(x) && x > 0.0; }

}  // namespace

void Profile1d::push(double duration, double a0, double j) noexcept {
  Segment s;
  s.duration = duration;
  s.a0 = a0;
  s.j = j;
  if (count_ > 0) {
    const Segment& prev = seg_[count_ - 1];
    const double t = prev.duration;
    s.t0 = prev.t0 + t;
    s.p0 = prev.p0 + prev.v0 * t + prev.a0 * t * t / 2.0 + prev.j * t * t * t / 6.0;
    s.v0 = prev.v0 + prev.a0 * t + prev.j * t * t / 2.0;
  }
  seg_[count_++] = s;
  duration_ = s.t0 + duration;
}

PlanStatus Profile1d::plan_trapezoid(double distance, double v_max, double a_max) noexcept {
  count_ = 0;
  duration_ = 0.0;
  if (!std::isfinite(distance) || distance < 0.0) return PlanStatus::kInvalidInput;
  if (!positive(v_max) || !positive(a_max)) return PlanStatus::kInvalidLimits;
  distance_ = distance;
  double ta = v_max / a_max;
  double tv = 0.0;
  if (distance >= v_max * ta) {
    tv = distance / v_max - ta;
  } else {
    ta = std::sqrt(distance / a_max);
  }
  push(ta, a_max, 0.0);
  push(tv, 0.0, 0.0);
  push(ta, -a_max, 0.0);
  peak_v_ = a_max * ta;
  peak_a_ = distance > 0.0 ? a_max : 0.0;
  peak_j_ = 0.0;  // impulses at the switching instants: a trapezoid is not jerk-limited
  return peak_v_ <= v_max * (1.0 + kLimitTolerance) ? PlanStatus::kOk : PlanStatus::kExceedsLimits;
}

PlanStatus Profile1d::plan_scurve(double distance, double v_max, double a_max, double j_max) noexcept {
  count_ = 0;
  duration_ = 0.0;
  if (!std::isfinite(distance) || distance < 0.0) return PlanStatus::kInvalidInput;
  if (!positive(v_max) || !positive(a_max) || !positive(j_max)) return PlanStatus::kInvalidLimits;
  distance_ = distance;
  // Acceleration phase: Tj of jerk, Ta in total; cruise Tv (Biagiotti & Melchiorri, §3.4).
  double tj, ta;
  if (v_max * j_max >= a_max * a_max) {
    tj = a_max / j_max;
    ta = tj + v_max / a_max;
  } else {
    tj = std::sqrt(v_max / j_max);
    ta = 2.0 * tj;
  }
  double tv = distance / v_max - ta;
  if (tv < 0.0) {
    tv = 0.0;
    if (distance >= 2.0 * a_max * a_max * a_max / (j_max * j_max)) {
      tj = a_max / j_max;
      ta = tj / 2.0 + std::sqrt(tj * tj / 4.0 + distance / a_max);
    } else {
      tj = std::cbrt(distance / (2.0 * j_max));
      ta = 2.0 * tj;
    }
  }
  const double a_peak = j_max * tj;
  const double tc = std::max(0.0, ta - 2.0 * tj);
  push(tj, 0.0, j_max);
  push(tc, a_peak, 0.0);
  push(tj, a_peak, -j_max);
  push(tv, 0.0, 0.0);
  push(tj, 0.0, -j_max);
  push(tc, -a_peak, 0.0);
  push(tj, -a_peak, j_max);
  peak_v_ = a_peak * (tj + tc);
  peak_a_ = a_peak;
  peak_j_ = distance > 0.0 ? j_max : 0.0;
  const double slack = 1.0 + kLimitTolerance;
  return peak_v_ <= v_max * slack && peak_a_ <= a_max * slack ? PlanStatus::kOk : PlanStatus::kExceedsLimits;
}

Profile1d::Sample Profile1d::sample(double t) const noexcept {
  Sample out;
  if (count_ == 0) return out;
  if (t >= duration_) {
    out.p = distance_;
    return out;
  }
  t = std::max(t, 0.0);
  int k = 0;
  while (k + 1 < count_ && t >= seg_[k + 1].t0) ++k;
  const Segment& s = seg_[k];
  const double d = t - s.t0;
  out.j = s.j;
  out.a = s.a0 + s.j * d;
  out.v = s.v0 + s.a0 * d + s.j * d * d / 2.0;
  out.p = s.p0 + s.v0 * d + s.a0 * d * d / 2.0 + s.j * d * d * d / 6.0;
  return out;
}

}  // namespace motion::control
