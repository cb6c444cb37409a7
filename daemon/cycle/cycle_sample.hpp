#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "daemon/cycle/motion_source.hpp"
#include "drivers/process_image.hpp"
#include "rt/capacities.hpp"
#include "rt/time.hpp"

namespace motion::daemon {

/// The state of the group at the end of its cycle; one per cycle crosses the state ring to
/// the non-RT side (telemetry, recorder, summary). A plain value.
enum class GroupState : std::uint8_t {
  kDisabled = 0,
  kEnabling = 1,
  kEnabled = 2,
  kStopping = 3,   ///< controlled stop: ramping down with the quick-stop deceleration
  kFault = 4,      ///< stopped after a fault; waits for an explicit fault reset
  kShutdown = 5,   ///< clean exit: stop, ramp torque to zero, disable
  kFinished = 6,   ///< shutdown done; the loop ends
};

const char* group_state_name(GroupState state) noexcept;

struct CycleSample {
  std::uint64_t cycle = 0;
  rt::Nanos t_k = 0;
  rt::Nanos wake_latency_ns = 0;
  std::uint8_t group = 0;
  GroupState state = GroupState::kDisabled;
  std::uint8_t axis_count = 0;
  std::uint8_t law = 0;  ///< the active law: an index into the group's prepared laws
  MotionSource source = MotionSource::kHold;  ///< where the reference came from
  std::array<double, rt::kMaxAxes> position_rad{};
  std::array<double, rt::kMaxAxes> velocity_rad_s{};   ///< the estimate the law used
  std::array<double, rt::kMaxAxes> torque_nm{};        ///< commanded (after limits)
  /// The drive's torque reading at the joint (N m), NaN where the drive reports none.
  std::array<double, rt::kMaxAxes> torque_measured_nm{};
  std::array<double, rt::kMaxAxes> reference_rad{};
  std::array<double, rt::kMaxAxes> reference_velocity_rad_s{};
  std::array<double, rt::kMaxAxes> following_error_rad{};
  std::array<std::uint16_t, rt::kMaxAxes> statusword{};
  std::array<drivers::OperatingMode, rt::kMaxAxes> mode{};
  /// The tool centre point, forward kinematics of the measured joints (m, base frame); valid
  /// only for a group whose robot has kinematics, and NaN when not valid.
  bool tcp_valid = false;
  std::array<double, 3> tcp_m{kNoTcp, kNoTcp, kNoTcp};
  /// The tool's orientation as a unit quaternion (w, x, y, z), base frame; identity for a tool
  /// that does not turn (the delta-3), NaN when tcp_valid is false.
  std::array<double, 4> tcp_quaternion{kNoTcp, kNoTcp, kNoTcp, kNoTcp};
  /// The active law is an interaction law (the Cartesian impedance, or compliant_force): the
  /// wrench and force targets below are its (compliant_force: the sensed contact force, no torque).
  bool impedance = false;
  /// The measured wrench the law used: fx, fy, fz (N), tx, ty, tz (N m), base axes, torque about
  /// the tool point (the environment's wrench on the tool); zero without a sensor.
  std::array<double, 6> wrench{};
  /// f_d per translation axis x, y, z (N); NaN where the axis is position-controlled.
  std::array<double, 3> force_target_n{kNoTcp, kNoTcp, kNoTcp};

  static constexpr double kNoTcp = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace motion::daemon
