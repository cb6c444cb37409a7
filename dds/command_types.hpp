#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dds/telemetry_types.hpp"
#include "rt/capacities.hpp"
#include "rt/time.hpp"

namespace motion::dds {

/// The commands motiond takes. The values are the wire codes of motion::msg::Command::kind.
enum class CommandKind : std::uint8_t {
  kEnable = 1,      ///< CiA 402 enable sequence on every axis of the group
  kDisable = 2,     ///< disable voltage / operation, no ramp
  kQuickStop = 3,   ///< group stop: ramp down with the quick-stop deceleration, then disable
  kFaultReset = 4,  ///< rising edge of controlword bit 7; leaves the group disabled
  kMove = 5,        ///< point-to-point move of the listed axes to `values` (rad)
  kTrajectory = 6,  ///< timed waypoints for the listed axes
  kJog = 7,         ///< velocity `values` (rad/s) until the deadman deadline passes
  kSetGains = 8,    ///< new gains for the listed axes, swapped at a cycle boundary
  kSetLaw = 9,      ///< a different control law; only while disabled
  kMoveCartesian = 10,  ///< a straight line of the tool point to `values` = x, y, z (m), from rest
  kImpedanceGains = 11, ///< the impedance law's K_d, B_d on `task_axis` (ramped, bumpless)
  kForceTarget = 12,    ///< the impedance law regulates the contact force on `task_axis` to `force_n`
  kForceClear = 13,     ///< back to position on `task_axis`
  /// Identify the group's dynamics: an excitation of `duration_s` designed for the group's model,
  /// recorded, fitted, and written as a URDF to `path`. The run is motiond's non-RT side's; its
  /// progress and outcome are in motiond/stats (IdentificationStatus).
  kIdentify = 14,
};
inline constexpr std::uint8_t kCommandKindMin = 1;
inline constexpr std::uint8_t kCommandKindMax = 14;
inline constexpr std::size_t kMaxPath = 255;

enum class TrajectoryType : std::uint8_t { kQuintic = 0, kTrapezoidal = 1, kJerkLimited = 2 };
inline constexpr std::uint8_t kTrajectoryTypeCount = 3;

/// Why a command was refused. The values are the wire codes of motion::msg::Reply::reason.
enum class RejectReason : std::uint8_t {
  kNone = 0,           ///< accepted
  kNonFinite = 1,      ///< NaN or Inf in a numeric field
  kOutOfLimits = 2,    ///< beyond a soft position limit or a v/a/j/deadline bound, or negative
  kUnknownAxis = 3,    ///< an axis name or index the group does not have
  kWrongState = 4,     ///< not allowed in the group's current state
  kStaleSequence = 5,  ///< sequence number not above the client's last one
  kMalformed = 6,      ///< unknown kind, counts that do not match, empty or oversized lists
  kBusy = 7,           ///< the RT command queue is full; try again
};

const char* command_kind_name(CommandKind kind) noexcept;
const char* reject_reason_name(RejectReason reason) noexcept;

/// A command as it arrived, decoded but not yet checked: anything may be wrong with it.
struct WaypointRequest {
  double time_s = 0.0;
  std::vector<double> positions_rad;
};

struct CommandRequest {
  std::string client_id;
  std::uint64_t request_id = 0;
  std::uint64_t sequence = 0;
  std::uint8_t kind = 0;                 ///< CommandKind wire code, possibly invalid
  std::vector<std::string> axes;         ///< names or decimal indices
  std::vector<double> values;
  double velocity_limit_rad_s = 0.0;     ///< 0 = the axis limit
  double acceleration_limit_rad_s2 = 0.0;
  double jerk_limit_rad_s3 = 0.0;
  std::uint8_t trajectory_type = 0;
  std::vector<WaypointRequest> waypoints;
  rt::Nanos deadline_ns = 0;             ///< jog deadman, relative to receipt
  AxisGains gains;
  std::string law;
  double duration_s = 0.0;  ///< move_cartesian: at least this long; 0 = as short as the limits allow
  std::string group;        ///< move_cartesian, impedance, force: the group's name; empty = the group served
  std::string task_axis;    ///< impedance, force: x, y, z, rx, ry, rz
  double stiffness = 0.0;   ///< impedance: K_d
  double damping = 0.0;     ///< impedance: B_d
  double force_n = 0.0;     ///< force: the target (N)
  std::string path;         ///< identify: the URDF to write (absolute)
};

inline constexpr std::size_t kMaxWaypoints = rt::kMaxCommandWaypoints;
inline constexpr std::size_t kMaxLawName = 31;

struct Waypoint {
  double time_s = 0.0;
  std::array<double, kMaxAxes> positions_rad{};  ///< in the order of Command::axes
};

/// A validated command, names resolved to axis indices of the group. Trivially copyable and of
/// fixed size so the daemon can pass it into the cycle through an SPSC queue unchanged.
struct Command {
  std::uint64_t request_id = 0;
  CommandKind kind = CommandKind::kDisable;
  std::uint8_t axis_count = 0;
  std::array<std::uint8_t, kMaxAxes> axes{};   ///< group axis indices, distinct
  std::array<double, kMaxAxes> values{};       ///< per listed axis: targets (rad) or velocities (rad/s)
  double velocity_limit_rad_s = 0.0;           ///< 0 = each axis's own limit
  double acceleration_limit_rad_s2 = 0.0;
  double jerk_limit_rad_s3 = 0.0;
  TrajectoryType trajectory = TrajectoryType::kQuintic;
  std::uint8_t waypoint_count = 0;
  std::array<Waypoint, kMaxWaypoints> waypoints{};
  rt::Nanos deadline_ns = 0;                   ///< jog: deadman, relative to `received`
  rt::Nanos received = 0;                      ///< CLOCK_MONOTONIC at validation
  AxisGains gains;
  std::array<char, kMaxLawName + 1> law{};     ///< NUL-terminated
  /// move_cartesian: the tool point's goal (m), and what the owner's motion check fills in: how
  /// long the line takes and the joint position it walked the line from.
  std::array<double, 3> cartesian_target_m{};
  double duration_s = 0.0;
  std::array<double, kMaxAxes> checked_from_rad{};
  std::uint8_t task_axis = 0;  ///< impedance, force: 0..5 = x, y, z, rx, ry, rz
  double stiffness = 0.0, damping = 0.0, force_n = 0.0;
  std::array<char, kMaxPath + 1> path{};  ///< identify: NUL-terminated, absolute
};

/// The answer to one command.
struct Reply {
  std::string client_id;
  std::uint64_t request_id = 0;
  bool accepted = false;
  RejectReason reason = RejectReason::kNone;
  std::string message;
};

}  // namespace motion::dds
