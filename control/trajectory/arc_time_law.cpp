#include "control/trajectory/arc_time_law.hpp"

#include <cmath>

namespace motion::control {
namespace {

bool positive(double x) noexcept { return std::isfinite(x) && x > 0.0; }
bool length_ok(double x) noexcept { return std::isfinite(x) && x >= 0.0; }

}  // namespace

PlanStatus ArcTimeLaw::plan_quintic(double length_m, double duration_s) noexcept {
  if (!length_ok(length_m) || !positive(duration_s)) return PlanStatus::kInvalidInput;
  kind_ = ArcTimeLawKind::kQuintic;
  length_ = length_m;
  duration_ = duration_s;
  return PlanStatus::kOk;
}

PlanStatus ArcTimeLaw::plan_trapezoid(double length_m, double speed_m_s, double acceleration_m_s2) noexcept {
  if (!length_ok(length_m)) return PlanStatus::kInvalidInput;
  if (!positive(speed_m_s) || !positive(acceleration_m_s2)) return PlanStatus::kInvalidLimits;
  const PlanStatus s = profile_.plan_trapezoid(length_m, speed_m_s, acceleration_m_s2);
  if (s != PlanStatus::kOk) return s;
  kind_ = ArcTimeLawKind::kTrapezoid;
  length_ = length_m;
  duration_ = profile_.duration();
  return PlanStatus::kOk;
}

PlanStatus ArcTimeLaw::plan_scurve(double length_m, double speed_m_s, double acceleration_m_s2,
                                   double jerk_m_s3) noexcept {
  if (!length_ok(length_m)) return PlanStatus::kInvalidInput;
  if (!positive(speed_m_s) || !positive(acceleration_m_s2) || !positive(jerk_m_s3)) return PlanStatus::kInvalidLimits;
  const PlanStatus s = profile_.plan_scurve(length_m, speed_m_s, acceleration_m_s2, jerk_m_s3);
  if (s != PlanStatus::kOk) return s;
  kind_ = ArcTimeLawKind::kScurve;
  length_ = length_m;
  duration_ = profile_.duration();
  return PlanStatus::kOk;
}

PlanStatus ArcTimeLaw::plan_constant_speed(double length_m, double speed_m_s) noexcept {
  if (!length_ok(length_m)) return PlanStatus::kInvalidInput;
  if (!positive(speed_m_s)) return PlanStatus::kInvalidLimits;
  kind_ = ArcTimeLawKind::kConstantSpeed;
  length_ = length_m;
  speed_ = speed_m_s;
  duration_ = length_m / speed_m_s;
  return PlanStatus::kOk;
}

ArcSample ArcTimeLaw::sample(double t_s) const noexcept {
  ArcSample out;
  const double t = std::fmin(std::fmax(t_s, 0.0), duration_);
  switch (kind_) {
    case ArcTimeLawKind::kQuintic: {
      const double tau = duration_ > 0.0 ? t / duration_ : 1.0;
      const double tau2 = tau * tau, tau3 = tau2 * tau;
      out.s_m = length_ * tau3 * (10.0 - 15.0 * tau + 6.0 * tau2);
      out.v_m_s = length_ / duration_ * 30.0 * tau2 * (1.0 - 2.0 * tau + tau2);
      out.a_m_s2 = length_ / (duration_ * duration_) * 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2);
      break;
    }
    case ArcTimeLawKind::kTrapezoid:
    case ArcTimeLawKind::kScurve: {
      const Profile1d::Sample s = profile_.sample(t);
      out.s_m = s.p;
      out.v_m_s = s.v;
      out.a_m_s2 = s.a;
      break;
    }
    case ArcTimeLawKind::kConstantSpeed:
      out.s_m = speed_ * t;
      out.v_m_s = t_s < duration_ ? speed_ : 0.0;
      break;
  }
  return out;
}

}  // namespace motion::control
