#pragma once

#include <cstdint>

#include "control/trajectory/limits.hpp"
#include "control/trajectory/profile_1d.hpp"

namespace motion::control {

enum class ArcTimeLawKind : std::uint8_t {
  kQuintic,        ///< rest to rest, s = L (10τ³ − 15τ⁴ + 6τ⁵), τ = t/T
  kTrapezoid,      ///< rest to rest, speed and acceleration limited (Profile1d)
  kScurve,         ///< rest to rest, jerk limited too (Profile1d)
  kConstantSpeed,  ///< s = v t from the first instant: the reference starts already moving
};

/// Where along a path at time t: arc length (m), its rate (m/s) and acceleration (m/s²).
struct ArcSample {
  double s_m = 0.0;
  double v_m_s = 0.0;
  double a_m_s2 = 0.0;
};

/// The time law on a path's arc length, from 0 to `length` (m). Planning and sampling are
/// allocation-free and RT-safe; sampling clamps t to [0, duration()].
class ArcTimeLaw {
 public:
  PlanStatus plan_quintic(double length_m, double duration_s) noexcept;
  PlanStatus plan_trapezoid(double length_m, double speed_m_s, double acceleration_m_s2) noexcept;
  PlanStatus plan_scurve(double length_m, double speed_m_s, double acceleration_m_s2, double jerk_m_s3) noexcept;
  PlanStatus plan_constant_speed(double length_m, double speed_m_s) noexcept;

  ArcSample sample(double t_s) const noexcept;
  double duration() const noexcept { return duration_; }
  double length() const noexcept { return length_; }
  ArcTimeLawKind kind() const noexcept { return kind_; }

 private:
  ArcTimeLawKind kind_ = ArcTimeLawKind::kQuintic;
  double length_ = 0.0;
  double duration_ = 0.0;
  double speed_ = 0.0;
  Profile1d profile_;
};

}  // namespace motion::control
