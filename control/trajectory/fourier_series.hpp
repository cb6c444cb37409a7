#pragma once

#include <array>
#include <cstdint>

#include "control/trajectory/limits.hpp"
#include "control/types.hpp"

namespace motion::control {

/// Harmonics a Fourier series may carry into the cycle (a fixed capacity: the series is a
/// plain value that crosses the command ring).
inline constexpr int kMaxHarmonics = 10;

/// A finite Fourier series per joint, in closed form (Swevers et al.):
///   q_j(t) = q0_j + Σ_{l=1..L} a_jl/(l ω) sin(l ω t) − b_jl/(l ω) cos(l ω t),   ω = 2π/T,
///   q̇_j(t) = Σ a_jl cos(l ω t) + b_jl sin(l ω t),   q̈_j(t) = Σ l ω (b_jl cos(l ω t) − a_jl sin(l ω t)).
/// A plain, trivially copyable value with fixed capacity; sampling is allocation-free, so the
/// cycle can play it directly, with no waypoints and no re-planning.
struct FourierSeries {
  double period_s = 0.0;
  std::uint8_t dof = 0;
  std::uint8_t harmonics = 0;
  std::array<double, kMaxJoints> offset_rad{};                          ///< q0
  std::array<std::array<double, kMaxHarmonics>, kMaxJoints> a{};        ///< velocity amplitudes (rad/s)
  std::array<std::array<double, kMaxHarmonics>, kMaxJoints> b{};

  double base_frequency_rad_s() const noexcept;
  /// The state at t (any t: the series repeats). RT-safe.
  void sample(double t_s, JointReference& out) const noexcept;
  /// Sizes, period and coefficients are usable (positive period, 1..kMaxHarmonics harmonics,
  /// 1..kMaxJoints joints, every number finite). RT-safe.
  bool valid() const noexcept;
  /// q̇(0) = 0 and q̈(0) = 0 within round-off: the series starts (and, being periodic, ends
  /// every period) at rest, where a rest-to-rest move can join it with continuous position,
  /// velocity and acceleration. RT-safe.
  bool at_rest_at_start() const noexcept;
};

/// Why a series does not stay within a group's limits.
enum class SeriesCheck : std::uint8_t {
  kOk = 0,
  kInvalid,       ///< not valid() or not at rest at its start
  kPosition,      ///< leaves [position_min, position_max] of some joint
  kVelocity,      ///< |q̇| above the joint's velocity limit
  kAcceleration,  ///< |q̈| above the joint's acceleration limit
};

/// Checks the series against per-joint position ranges and velocity and acceleration limits,
/// rigorously: the peak of each quantity between `samples` equally spaced states per period is
/// at most the sampled peak plus half the spacing times the bound of its derivative
/// (Σ_l (l ω)^k √(a² + b²)), so a series that passes stays within the limits at every instant.
/// `failing_joint` names the first joint that does not (−1 when it passes). RT-safe, but
/// O(samples · dof · harmonics): for the non-RT side's command check.
SeriesCheck check_series(const FourierSeries& series, const JointVector& position_min_rad,
                         const JointVector& position_max_rad, const JointLimits& limits, int samples,
                         int& failing_joint) noexcept;

}  // namespace motion::control
