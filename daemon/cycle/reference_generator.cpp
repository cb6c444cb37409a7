#include "daemon/cycle/reference_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "daemon/cycle/trajectory_command.hpp"

namespace motion::daemon {

using rt::EventCode;
using rt::Severity;

const char* motion_source_name(MotionSource source) noexcept {
  switch (source) {
    case MotionSource::kHold: return "hold";
    case MotionSource::kProgram: return "program";
    case MotionSource::kMove: return "move";
    case MotionSource::kTrajectory: return "trajectory";
    case MotionSource::kJog: return "jog";
    case MotionSource::kStopRamp: return "stop_ramp";
    case MotionSource::kCartesian: return "cartesian";
    case MotionSource::kExcitation: return "excitation";
  }
  return "unknown";
}

ReferenceGenerator::ReferenceGenerator(const GroupParams& params)
    : params_(params), program_enabled_(params.program.enabled) {
  const Eigen::Index n = params_.dof;
  axis_limits_.velocity.resize(n);
  axis_limits_.acceleration.resize(n);
  axis_limits_.jerk.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const AxisLimits& l = params_.limits[static_cast<std::size_t>(i)];
    axis_limits_.velocity[i] = l.velocity_rad_s;
    axis_limits_.acceleration[i] = l.acceleration_rad_s2;
    axis_limits_.jerk[i] = l.jerk_rad_s3;
  }
  queued_.limits = axis_limits_;
  reference_.resize(n);
  cartesian_reference_.resize(n);
}

bool ReferenceGenerator::in_motion() const noexcept {
  switch (source_) {
    case MotionSource::kMove:
    case MotionSource::kTrajectory:
    case MotionSource::kCartesian:
    case MotionSource::kStopRamp:
    case MotionSource::kExcitation: return true;
    case MotionSource::kProgram: return program_phase_ == ProgramPhase::kSegment;
    case MotionSource::kHold:
    case MotionSource::kJog: return false;
  }
  return false;
}

void ReferenceGenerator::follow(const control::JointState& measured) noexcept {
  reference_.position = measured.position;
  reference_.velocity = measured.velocity;
  reference_.acceleration.setZero();
  source_ = MotionSource::kHold;
  queued_.present = false;
  series_pending_ = false;
}

void ReferenceGenerator::start_from(const control::JointState& measured) noexcept {
  follow(measured);
  if (!reference_.velocity.isZero(0.0)) source_ = MotionSource::kStopRamp;
}

void ReferenceGenerator::stop() noexcept {
  source_ = MotionSource::kStopRamp;
  queued_.present = false;
  series_pending_ = false;
  program_phase_ = ProgramPhase::kDwell;
  dwell_end_ = 0;  // after the next enable the program goes on at once, to its next waypoint
  // A circle starts at its start: after a stop the program moves back there first.
  if (params_.program.circle.enabled) next_waypoint_ = 0;
}

void ReferenceGenerator::hold_still() noexcept {
  source_ = MotionSource::kHold;
  series_pending_ = false;
  rest();
}

void ReferenceGenerator::rest() noexcept {
  reference_.velocity.setZero();
  reference_.acceleration.setZero();
}

control::PlanStatus ReferenceGenerator::plan_move(rt::Nanos start, const std::array<double, rt::kMaxAxes>& target,
                                                  double duration_s, control::MotionShape shape,
                                                  const control::JointLimits& limits, MotionSource source) noexcept {
  const Eigen::Index n = params_.dof;
  control::JointVector goal(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const AxisLimits& l = params_.limits[static_cast<std::size_t>(i)];
    goal[i] = std::clamp(target[static_cast<std::size_t>(i)], l.position_min_rad, l.position_max_rad);
  }
  const control::PlanStatus s = motion_.plan_move(shape, reference_.position, goal, limits, duration_s);
  if (s != control::PlanStatus::kOk) return s;
  segment_start_ = start;
  source_ = source;
  series_pending_ = false;  // a motion planned now is not an excitation's move to its start
  if (source == MotionSource::kProgram) program_phase_ = ProgramPhase::kSegment;
  return s;
}

CommandResult ReferenceGenerator::move(const GroupCommand& c, rt::Nanos t_k, control::PlanStatus& status) noexcept {
  if (source_ == MotionSource::kJog) return CommandResult::kBusy;
  // An operator's move ends the demonstration program. A move starts from rest on the
  // reference, so one that arrives during a motion waits for its end.
  program_enabled_ = false;
  if (source_ == MotionSource::kProgram && program_phase_ == ProgramPhase::kDwell) source_ = MotionSource::kHold;
  std::array<double, rt::kMaxAxes> target{};
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const auto a = static_cast<std::size_t>(i);
    target[a] = ((c.axis_mask >> i) & 1u) ? c.target_rad[a] : std::numeric_limits<double>::quiet_NaN();
  }
  const control::JointLimits limits =
      control::bounded(axis_limits_, c.velocity_limit_rad_s, c.acceleration_limit_rad_s2, c.jerk_limit_rad_s3);
  if (in_motion()) {
    queued_ = {true, target, c.duration_s, c.shape, limits};
    return CommandResult::kAccepted;
  }
  // Unaddressed axes keep where they are (a queued move: where the running motion ends).
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    double& t = target[static_cast<std::size_t>(i)];
    if (std::isnan(t)) t = reference_.position[i];
  }
  status = plan_move(t_k, target, c.duration_s, c.shape, limits, MotionSource::kMove);
  return status == control::PlanStatus::kOk ? CommandResult::kAccepted : CommandResult::kPlanFailed;
}

CommandResult ReferenceGenerator::trajectory(const GroupCommand& c, rt::Nanos t_k, control::PlanStatus& status) noexcept {
  // Like a move: from rest on the current reference, so not while a motion or a jog runs.
  if (source_ == MotionSource::kJog || in_motion() || c.waypoint_count == 0 ||
      c.waypoint_count > GroupCommand::kMaxWaypoints) {
    return CommandResult::kBusy;
  }
  status = plan_trajectory(c, reference_.position, axis_limits_, motion_);
  if (status != control::PlanStatus::kOk) return CommandResult::kPlanFailed;
  program_enabled_ = false;  // an operator's motion ends the demonstration program
  segment_start_ = t_k;
  source_ = MotionSource::kTrajectory;
  series_pending_ = false;
  return CommandResult::kAccepted;
}

CommandResult ReferenceGenerator::jog(const GroupCommand& c, rt::Nanos t_k) noexcept {
  if (in_motion()) return CommandResult::kBusy;
  program_enabled_ = false;
  if (source_ != MotionSource::kJog) jog_velocity_.fill(0.0);  // a new jog session: unaddressed axes stand
  source_ = MotionSource::kJog;
  jog_expired_ = false;
  jog_deadline_ = t_k + c.deadline_ns;  // each new jog command refreshes the deadman
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const auto a = static_cast<std::size_t>(i);
    if ((c.axis_mask >> i) & 1u) {
      const double v_max = params_.limits[a].velocity_rad_s;
      jog_velocity_[a] = std::clamp(c.velocity_rad_s[a], -v_max, v_max);
    }
  }
  return CommandResult::kAccepted;
}

CommandResult ReferenceGenerator::cartesian_move(const GroupCommand& c, rt::Nanos t_k,
                                                 control::KinematicsStatus& status) noexcept {
  if (cartesian_ == nullptr || source_ == MotionSource::kJog || in_motion()) return CommandResult::kBusy;
  // The line was walked from `checked_from_rad`; from anywhere else it is another line.
  constexpr double kSameStart_rad = 1e-9;
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    if (!(std::abs(reference_.position[i] - c.checked_from_rad[static_cast<std::size_t>(i)]) <= kSameStart_rad)) {
      return CommandResult::kBusy;
    }
  }
  const control::Vec3 target(c.cartesian_target_m[0], c.cartesian_target_m[1], c.cartesian_target_m[2]);
  status = cartesian_->start_line(reference_.position, target, c.duration_s);
  if (status != control::KinematicsStatus::kOk) return CommandResult::kPlanFailed;
  program_enabled_ = false;  // an operator's motion ends the demonstration program
  segment_start_ = t_k;
  source_ = MotionSource::kCartesian;
  return CommandResult::kAccepted;
}

void ReferenceGenerator::dwell(rt::Nanos t_k) noexcept {
  source_ = MotionSource::kProgram;
  program_phase_ = ProgramPhase::kDwell;
  dwell_end_ = t_k + rt::from_seconds(params_.program.dwell_s);
}

void ReferenceGenerator::step_cartesian(rt::Nanos t_k, rt::EventSink& events) noexcept {
  const double t = rt::to_seconds(t_k - segment_start_);
  const double end = cartesian_->duration_s();
  const control::KinematicsStatus s = cartesian_->sample(std::fmin(t, end), cartesian_reference_);
  if (s != control::KinematicsStatus::kOk) {
    // The path was walked before it ran, so this is not expected; the reference keeps its last
    // good state and ramps to rest with the axes' deceleration. −100 − status says why.
    events.post(Severity::kWarning, EventCode::kCommandRejected, -1, 0.0, -100.0 - static_cast<double>(s));
    source_ = MotionSource::kStopRamp;
    return;
  }
  reference_.position = cartesian_reference_.position;
  reference_.velocity = cartesian_reference_.velocity;
  reference_.acceleration = cartesian_reference_.acceleration;
  if (t < end) return;
  rest();  // the time law ends at rest
  events.post(Severity::kInfo, EventCode::kMotionDone, -1, static_cast<double>(next_waypoint_));
  source_ = MotionSource::kHold;
  if (queued_.present) {
    start_queued(t_k, events);
  } else if (program_enabled_ && params_.program.circle.enabled) {
    dwell(t_k);
  }
}

void ReferenceGenerator::finish_motion(rt::Nanos t_k, rt::EventSink& events) noexcept {
  motion_.sample(motion_.duration(), reference_);  // exactly on the goal, at rest
  events.post(Severity::kInfo, EventCode::kMotionDone, -1, static_cast<double>(next_waypoint_));
  source_ = MotionSource::kHold;
  if (queued_.present) {
    start_queued(t_k, events);
  } else if (program_enabled_) {
    dwell(t_k);
  }
}

void ReferenceGenerator::start_queued(rt::Nanos t_k, rt::EventSink& events) noexcept {
  queued_.present = false;
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    double& t = queued_.target[static_cast<std::size_t>(i)];
    if (std::isnan(t)) t = reference_.position[i];
  }
  if (plan_move(t_k, queued_.target, queued_.duration_s, queued_.shape, queued_.limits, MotionSource::kMove) !=
      control::PlanStatus::kOk) {
    events.post(Severity::kWarning, EventCode::kCommandRejected, -1, 0.0, 0.0);
  }
}

void ReferenceGenerator::step_program(rt::Nanos t_k) noexcept {
  const ProgramParams& p = params_.program;
  if (!program_enabled_ || p.waypoint_count == 0) return;
  if (source_ == MotionSource::kProgram && t_k < dwell_end_) return;
  source_ = MotionSource::kHold;
  if (next_waypoint_ >= p.waypoint_count && p.circle.enabled) {
    // At the circle's start (its one waypoint): trace it, once or again and again.
    if (cartesian_ == nullptr || !cartesian_->has_circle() || (circle_runs_ > 0 && !p.repeat)) return;
    cartesian_->start_circle();
    ++circle_runs_;
    segment_start_ = t_k;
    source_ = MotionSource::kCartesian;
    return;
  }
  if (next_waypoint_ >= p.waypoint_count) {
    if (!p.repeat) return;
    next_waypoint_ = 0;
  }
  plan_move(t_k, p.waypoints[next_waypoint_], p.move_time_s, control::MotionShape::kQuintic, axis_limits_,
            MotionSource::kProgram);
  ++next_waypoint_;
}

bool ReferenceGenerator::ramp_to_standstill(double dt) noexcept {
  bool still = true;
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    double& v = reference_.velocity[i];
    const double dv = params_.limits[static_cast<std::size_t>(i)].acceleration_rad_s2 * dt;
    const double v_next = std::abs(v) <= dv ? 0.0 : v - std::copysign(dv, v);
    reference_.acceleration[i] = (v_next - v) / dt;
    reference_.position[i] += 0.5 * (v + v_next) * dt;
    v = v_next;
    still = still && v == 0.0;
  }
  return still;
}

void ReferenceGenerator::step_jog(const rt::CycleTiming& timing, rt::EventSink& events) noexcept {
  const double dt = rt::to_seconds(timing.period_ns);
  if (!jog_expired_ && timing.t_k >= jog_deadline_) {
    // docs/faults.md row 13: the streaming client went quiet; ramp to zero and report.
    jog_expired_ = true;
    jog_velocity_.fill(0.0);
    events.post(Severity::kWarning, EventCode::kCommandDeadline, -1, rt::to_seconds(timing.t_k - jog_deadline_));
  }
  bool still = true;
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const auto a = static_cast<std::size_t>(i);
    const AxisLimits& lim = params_.limits[a];
    double& v = reference_.velocity[i];
    const double dv = lim.acceleration_rad_s2 * dt;
    const double v_next = v + std::clamp(jog_velocity_[a] - v, -dv, dv);
    reference_.acceleration[i] = (v_next - v) / dt;
    reference_.position[i] += 0.5 * (v + v_next) * dt;
    v = v_next;
    // A jog stops at the soft limits, with the deceleration the axis can give.
    const double braking = v * v / (2.0 * lim.acceleration_rad_s2);
    if ((v > 0.0 && reference_.position[i] + braking >= lim.position_max_rad) ||
        (v < 0.0 && reference_.position[i] - braking <= lim.position_min_rad)) {
      jog_velocity_[a] = 0.0;
    }
    still = still && v == 0.0 && jog_velocity_[a] == 0.0;
  }
  if (still && jog_expired_) source_ = MotionSource::kHold;
}

StepResult ReferenceGenerator::step(const rt::CycleTiming& timing, rt::EventSink& events) noexcept {
  StepResult result;
  const rt::Nanos t_k = timing.t_k;
  switch (source_) {
    case MotionSource::kStopRamp:
      if (ramp_to_standstill(rt::to_seconds(timing.period_ns))) {
        source_ = MotionSource::kHold;
        result.ramp_done = true;
        // Only the ramp that starts tracking can have a move waiting: a stop drops them.
        if (queued_.present) {
          start_queued(t_k, events);
          if (in_motion()) motion_.sample(0.0, reference_);
        }
      }
      return result;
    case MotionSource::kJog:
      step_jog(timing, events);
      return result;
    case MotionSource::kCartesian:
      step_cartesian(t_k, events);
      return result;
    default:
      break;
  }
  if (source_ == MotionSource::kExcitation) {
    step_excitation(t_k, events);
    if (source_ == MotionSource::kExcitation) return result;
  } else if (in_motion() && rt::to_seconds(t_k - segment_start_) >= motion_.duration() && series_pending_) {
    // The move to the series' start is over: the series runs from the instant it ended.
    series_pending_ = false;
    series_start_ = segment_start_ + rt::from_seconds(motion_.duration());
    source_ = MotionSource::kExcitation;
    step_excitation(t_k, events);
    return result;
  }
  if (in_motion()) {
    if (rt::to_seconds(t_k - segment_start_) >= motion_.duration()) finish_motion(t_k, events);
  } else {
    step_program(t_k);
    if (source_ == MotionSource::kCartesian) {  // the program's circle starts this cycle
      step_cartesian(t_k, events);
      return result;
    }
  }
  if (in_motion()) {
    motion_.sample(rt::to_seconds(t_k - segment_start_), reference_);
  } else {
    rest();
  }
  return result;
}

}  // namespace motion::daemon
