#pragma once

#include <array>
#include <cstdint>

#include "control/trajectory/fourier_series.hpp"
#include "control/trajectory/planned_motion.hpp"
#include "drivers/process_image.hpp"
#include "rt/capacities.hpp"

namespace motion::daemon {

/// A command for one group, already validated on the non-RT side, as it crosses the command
/// ring into the cycle. A plain value; the cycle re-checks only what can change in between
/// (the group's state).
struct GroupCommand {
  enum class Type : std::uint8_t {
    kEnable,
    kDisable,
    kQuickStop,
    kFaultReset,
    kMove,      ///< `shape` to `target_rad` (at least `duration_s` for a quintic) from rest
    kShutdown,  ///< clean exit: stop, ramp torque to zero, disable, finish
    kEStop,     ///< like quick stop, then latched as a fault
    kJog,       ///< velocity `velocity_rad_s` on the masked axes until `deadline_ns` after receipt
    kSetGains,  ///< PID gains of the masked axes, swapped at this cycle boundary
    kTrajectory,  ///< through `waypoint_rad` at `waypoint_time_s` (from receipt) on the masked axes
    kSetLaw,      ///< the group's prepared law `law_index`; only while disabled
    /// A straight line of the tool point to `cartesian_target_m` in `duration_s` (quintic on the
    /// arc), through the robot's IK every cycle, from rest at `checked_from_rad`: the joint
    /// position the command check walked the line from (the cycle refuses it from anywhere else).
    kCartesianMove,
    /// A quintic move from rest (at least `duration_s`, within the move bounds below) to the
    /// start of `excitation`, then `periods` periods of that series, sampled in closed form.
    kExcitation,
    /// The impedance law's K_d = `stiffness`, B_d = `damping` on `task_axis`, reached over its
    /// gain ramp (checked against the discrete-time rule on the non-RT side and again here).
    kImpedanceGains,
    /// Regulate the contact force along translation `task_axis` to `force_n` (the impedance
    /// law's force loop); checked against the torque limits at the measured pose here.
    kForceTarget,
    kForceClear,  ///< back to position along `task_axis`
  };
  /// Waypoints of one trajectory command: the path also passes the start.
  static constexpr std::size_t kMaxWaypoints = rt::kMaxCommandWaypoints;
  Type type = Type::kDisable;
  std::uint8_t group = 0;
  std::uint64_t sequence = 0;
  std::uint8_t axis_mask = 0xFF;  ///< bit i: group axis i is addressed (move, jog, gains)
  std::array<double, rt::kMaxAxes> target_rad{};       ///< move: targets of the masked axes
  std::array<double, rt::kMaxAxes> velocity_rad_s{};   ///< jog: velocities of the masked axes
  double duration_s = 0.0;                                  ///< move: at least this long
  std::int64_t deadline_ns = 0;                             ///< jog: deadman, relative to receipt
  struct Gains {
    double kp = 0.0, ki = 0.0, kd = 0.0, kaw = 0.0;
  } gains;
  control::MotionShape shape = control::MotionShape::kQuintic;  ///< move
  /// move, trajectory: bounds for this motion, 0 = each axis's own limit (never above it)
  double velocity_limit_rad_s = 0.0, acceleration_limit_rad_s2 = 0.0, jerk_limit_rad_s3 = 0.0;
  std::uint8_t waypoint_count = 0;
  std::array<double, kMaxWaypoints> waypoint_time_s{};  ///< strictly increasing, > 0
  std::array<std::array<double, rt::kMaxAxes>, kMaxWaypoints> waypoint_rad{};
  std::uint8_t law_index = 0;  ///< set-law: index into the group's prepared laws
  std::array<double, 3> cartesian_target_m{};           ///< cartesian move: the tool point's goal
  std::array<double, rt::kMaxAxes> checked_from_rad{};  ///< cartesian move: where it was checked from
  /// excitation: the series (at rest at its start, within the axes' limits: checked on the
  /// non-RT side by control::check_series) and how many periods to play.
  control::FourierSeries excitation;
  std::uint32_t periods = 0;
  std::uint8_t task_axis = 0;           ///< impedance gains, force target: 0..5 = x, y, z, rx, ry, rz
  double stiffness = 0.0, damping = 0.0;  ///< impedance gains (N/m, N s/m; N m/rad, N m s/rad)
  double force_n = 0.0;                   ///< force target: the environment's force on the tool
};

static_assert(static_cast<std::size_t>(control::kMaxWaypoints) == GroupCommand::kMaxWaypoints + 1,
              "the path planner holds a trajectory command's waypoints and the start");
static_assert(rt::kMaxAxes <= 8 * sizeof(GroupCommand::axis_mask), "one mask bit per axis");

}  // namespace motion::daemon
