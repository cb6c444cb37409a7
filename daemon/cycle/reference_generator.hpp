#pragma once

#include <array>
#include <cstdint>

#include "control/trajectory/planned_motion.hpp"
#include "daemon/cycle/cartesian_path.hpp"
#include "control/types.hpp"
#include "daemon/cycle/group_command.hpp"
#include "daemon/cycle/group_params.hpp"
#include "daemon/cycle/motion_source.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/event_sink.hpp"

namespace motion::daemon {

/// How the generator took a command.
enum class CommandResult : std::uint8_t {
  kAccepted,    ///< running from this cycle on (or queued behind the running motion)
  kBusy,        ///< not now: the current source does not allow it
  kPlanFailed,  ///< the motion cannot be planned within the limits; nothing changed
};

/// What one step did, for the group's state machine.
struct StepResult {
  bool ramp_done = false;  ///< a stop ramp reached standstill this cycle
};

/// The group's reference, ruckig-style: commands in, one JointReference per cycle out, at
/// the cycle's nominal time t_k. It knows the axes' v/a/j limits and the program; it does not
/// know the drives or the group's state (the group asks it only for what that state allows).
/// Every method is RT-safe; the events it posts (motion done, deadline, rejected queued move)
/// go to the cycle's sink.
class ReferenceGenerator {
 public:
  explicit ReferenceGenerator(const GroupParams& params);

  MotionSource source() const noexcept { return source_; }
  /// A move, trajectory or stop ramp is running (or a program segment): the reference moves.
  bool in_motion() const noexcept;
  const control::JointReference& reference() const noexcept { return reference_; }

  /// Not tracking: the reference is the measured state, so that enabling starts from it. RT-safe.
  void follow(const control::JointState& measured) noexcept;
  /// Tracking starts (the drives are enabled): from the measured state, at rest if it is at
  /// rest, else ramping to rest from the measured velocity with the deceleration limits, so
  /// neither position nor torque jumps. Commands wait for that ramp like for a motion. RT-safe.
  void start_from(const control::JointState& measured) noexcept;
  /// A group stop: ramp to standstill from the current reference; queued motions are dropped
  /// and the program resumes at its next waypoint after the next enable. RT-safe.
  void stop() noexcept;
  /// Holds the reference where it is, at rest (clean exit). RT-safe.
  void hold_still() noexcept;

  /// Operator commands; the caller has checked that the group is enabled. RT-safe.
  CommandResult move(const GroupCommand& command, rt::Nanos t_k, control::PlanStatus& status) noexcept;
  CommandResult trajectory(const GroupCommand& command, rt::Nanos t_k, control::PlanStatus& status) noexcept;
  CommandResult jog(const GroupCommand& command, rt::Nanos t_k) noexcept;
  /// A Cartesian line (GroupCommand::kCartesianMove): only from rest at the joint position the
  /// command check walked it from, never queued. kBusy otherwise or without kinematics;
  /// kPlanFailed with `status` when the line cannot start. RT-safe.
  CommandResult cartesian_move(const GroupCommand& command, rt::Nanos t_k, control::KinematicsStatus& status) noexcept;

  /// The group's Cartesian source (its robot's kinematics), null without. Set-up only.
  void set_cartesian(CartesianPath* path) noexcept { cartesian_ = path; }
  /// From rest: a quintic move (source kMove) to the series' start, then its periods in closed
  /// form (source kExcitation), then at rest at the start again (motion done). The series must
  /// be valid, of the group's size and at rest at its start (kInvalidInput otherwise); its
  /// limits were checked on the non-RT side (control::check_series). RT-safe.
  CommandResult excitation(const GroupCommand& command, rt::Nanos t_k, control::PlanStatus& status) noexcept;

  /// Advances the reference to t_k. RT-safe.
  StepResult step(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;

 private:
  enum class ProgramPhase : std::uint8_t { kSegment, kDwell };

  control::PlanStatus plan_move(rt::Nanos start, const std::array<double, rt::kMaxAxes>& target, double duration_s,
                                control::MotionShape shape, const control::JointLimits& limits,
                                MotionSource source) noexcept;
  void finish_motion(rt::Nanos t_k, rt::EventSink& events) noexcept;
  void start_queued(rt::Nanos t_k, rt::EventSink& events) noexcept;
  void step_program(rt::Nanos t_k) noexcept;
  void step_jog(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;
  void step_cartesian(rt::Nanos t_k, rt::EventSink& events) noexcept;
  void dwell(rt::Nanos t_k) noexcept;
  bool ramp_to_standstill(double dt_s) noexcept;
  void step_excitation(rt::Nanos t_k, rt::EventSink& events) noexcept;
  void rest() noexcept;

  const GroupParams& params_;
  control::JointLimits axis_limits_;  ///< each axis's own v, a, j
  MotionSource source_ = MotionSource::kHold;
  control::JointReference reference_;
  control::PlannedMotion motion_;
  rt::Nanos segment_start_ = 0;

  bool program_enabled_;  ///< until an operator's motion ends the demonstration
  ProgramPhase program_phase_ = ProgramPhase::kDwell;
  std::size_t next_waypoint_ = 0;
  rt::Nanos dwell_end_ = 0;

  /// A move that arrived while a motion ran: it starts from that motion's end.
  struct QueuedMove {
    bool present = false;
    std::array<double, rt::kMaxAxes> target{};
    double duration_s = 0.0;
    control::MotionShape shape = control::MotionShape::kQuintic;
    control::JointLimits limits;
  } queued_;

  CartesianPath* cartesian_ = nullptr;
  control::JointReference cartesian_reference_;  ///< a path's sample, taken only when it succeeds
  std::size_t circle_runs_ = 0;
  /// The excitation command's series; `series_pending_` while the move to its start runs.
  control::FourierSeries series_;
  std::uint32_t series_periods_ = 0;
  bool series_pending_ = false;
  rt::Nanos series_start_ = 0;

  bool jog_expired_ = false;
  rt::Nanos jog_deadline_ = 0;
  std::array<double, rt::kMaxAxes> jog_velocity_{};
};

}  // namespace motion::daemon
