#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "control/types.hpp"
#include "drivers/process_image.hpp"
#include "rt/capacities.hpp"
#include "rt/time.hpp"

namespace motion::daemon {

/// One axis's limits, in the units of the names; the safety monitor and the reference
/// generator read them, the assembly fills them from the axis's config.
struct AxisLimits {
  double position_min_rad = -1e9;
  double position_max_rad = 1e9;
  double velocity_rad_s = 1.0;
  double acceleration_rad_s2 = 1.0;  ///< also the quick-stop deceleration
  double jerk_rad_s3 = 10.0;
  double torque_nm = 1.0;
  double following_error_rad = 0.1;              ///< base of the following-error limit
  double following_error_velocity_gain_s = 0.0;  ///< limit = base + k·|v_ref| (s)
  double velocity_fault_rad_s = 1e9;             ///< |v| above this → axis fault
};

/// A program circle as the cycle takes it (config's program.circle, validated): one revolution
/// rest to rest from centre + r·e₁ (e₁ the start direction in the plane), right-handed about
/// the normal, under a quintic in `duration_s` or a trapezoid of `speed_m_s`, `acceleration_m_s2`.
struct CircleParams {
  bool enabled = false;
  std::array<double, 3> centre_m{};
  double radius_m = 0.0;
  std::array<double, 3> normal{0.0, 0.0, 1.0};
  std::array<double, 3> start_direction{1.0, 0.0, 0.0};
  bool trapezoid = false;
  double duration_s = 0.0;
  double speed_m_s = 0.0;
  double acceleration_m_s2 = 0.0;
};

/// The demonstration program: move through waypoints with a dwell at each, optionally forever.
/// With a circle its one waypoint is the circle's start (the joints there), and after reaching
/// it the group traces the circle, dwells, and traces it again while `repeat`.
struct ProgramParams {
  bool enabled = false;
  bool auto_enable = false;
  bool repeat = false;
  std::size_t waypoint_count = 0;
  std::array<std::array<double, rt::kMaxAxes>, rt::kMaxProgramWaypoints> waypoints{};
  double move_time_s = 1.0;
  double dwell_s = 0.0;
  CircleParams circle;
};

/// The same mode for every axis.
constexpr std::array<drivers::OperatingMode, rt::kMaxAxes> all_axes(drivers::OperatingMode mode) {
  std::array<drivers::OperatingMode, rt::kMaxAxes> out{};
  out.fill(mode);
  return out;
}

/// Everything a group needs in the cycle, fixed before activation: plain values, no names
/// beyond the one for logs, nothing from the configuration's text.
struct GroupParams {
  std::string name;  ///< for logs only, never read in the cycle
  std::uint8_t index = 0;
  Eigen::Index dof = 0;
  rt::Nanos period_ns = rt::kNanosPerMilli;  ///< the loop's period: the estimator's nominal step
  std::array<AxisLimits, rt::kMaxAxes> limits{};
  /// Each axis's CiA 402 mode, sent in every command (6060h) and reported in every sample.
  /// CST: the law's torque goes to the drive. CSP/CSV: the drive closes its own loop on the
  /// reference position/velocity; the law still runs, and its torque goes out as the offset.
  std::array<drivers::OperatingMode, rt::kMaxAxes> modes = all_axes(drivers::OperatingMode::kCyclicSyncTorque);
  double velocity_filter_hz = 150.0;
  rt::Nanos enable_timeout_ns = rt::kNanosPerSecond;
  std::uint32_t stale_limit_cycles = 3;  ///< feedback not fresh this many cycles → fault
  double shutdown_torque_ramp_s = 0.1;   ///< clean exit: torque ramps to zero over this
  rt::Nanos disable_timeout_ns = 200 * rt::kNanosPerMilli;
  ProgramParams program;
};

}  // namespace motion::daemon
