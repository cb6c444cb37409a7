#include "daemon/axis_group.hpp"
#include "daemon/trajectory_command.hpp"

#include "control/laws/pid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motion::daemon {

using drivers::cia402::DriveState;
using drivers::cia402::Goal;
using rt::EventCode;
using rt::Severity;

AxisGroup::AxisGroup(const GroupParams& params, LawBundle law) : params_(params), law_(nullptr) {
  add_law(std::move(law));
  law_ = laws_.front().law.get();
  const Eigen::Index n = params_.dof;
  axis_limits_.velocity.resize(n);
  axis_limits_.acceleration.resize(n);
  axis_limits_.jerk.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    axis_limits_.velocity[i] = params_.limits[i].velocity_rad_s;
    axis_limits_.acceleration[i] = params_.limits[i].acceleration_rad_s2;
    axis_limits_.jerk[i] = params_.limits[i].jerk_rad_s3;
  }
  pending_limits_ = axis_limits_;
  reference_.resize(n);
  state_estimate_.resize(n);
  previous_position_.setZero(n);
  tau_.setZero(n);
  torque_limit_.setZero(n);
  for (Eigen::Index i = 0; i < n; ++i) torque_limit_[i] = params_.limits[i].torque_nm;
  pending_enable_ = params_.program.enabled && params_.program.auto_enable;
}

void AxisGroup::add_law(LawBundle law) {
  if (!law.law) throw std::invalid_argument("group '" + params_.name + "': no control law");
  if (law.law->dof() != params_.dof) throw std::invalid_argument("group '" + params_.name + "': law and group differ in size");
  laws_.push_back(std::move(law));
}

void AxisGroup::reject(const GroupCommand& c, double why, drivers::EventSink& events) noexcept {
  events.post(Severity::kWarning, EventCode::kCommandRejected, -1, static_cast<double>(c.sequence), why);
}

void AxisGroup::bind(std::size_t i, const drivers::AxisFeedback* feedback, drivers::AxisCommand* command) {
  if (i >= static_cast<std::size_t>(params_.dof)) throw std::out_of_range("group axis index");
  feedback_[i] = feedback;
  command_[i] = command;
}

void AxisGroup::set_state(GroupState next, drivers::EventSink& events) noexcept {
  if (next == state_) return;
  events.post(next == GroupState::kFault ? Severity::kWarning : Severity::kInfo, EventCode::kStateChange,
              -1, static_cast<double>(next), static_cast<double>(state_));
  state_ = next;
  state_since_ = now_;
}

void AxisGroup::start_stop(GroupState after, drivers::EventSink& events) noexcept {
  moving_ = false;
  pending_move_ = false;
  jogging_ = false;
  dwelling_ = false;
  // A stop that ends in a fault must not be softened into a plain stop by a later request.
  if (state_ == GroupState::kStopping && after_stop_ == GroupState::kFault) after = GroupState::kFault;
  after_stop_ = after;
  const bool tracking = state_ == GroupState::kEnabled || state_ == GroupState::kStopping;
  set_state(tracking ? GroupState::kStopping : after, events);
}

void AxisGroup::fault_stop(EventCode code, int axis, double value, double limit, drivers::EventSink& events) noexcept {
  events.post(Severity::kFault, code, axis, value, limit);
  if (code == EventCode::kNonFinite || code == EventCode::kFeedbackStale || code == EventCode::kPositionLimit ||
      code == EventCode::kVelocityLimit) {
    drive_side_stop_ = true;
  }
  if (state_ == GroupState::kFault || state_ == GroupState::kFinished) return;
  if (state_ == GroupState::kShutdown) return;  // already stopping for good
  start_stop(GroupState::kFault, events);
}

void AxisGroup::apply(const GroupCommand& c, rt::Nanos t_k, drivers::EventSink& events) noexcept {
  now_ = t_k;
  switch (c.type) {
    case GroupCommand::Type::kEnable:
      if (state_ == GroupState::kDisabled) pending_enable_ = true;
      break;
    case GroupCommand::Type::kDisable:
      pending_enable_ = false;
      if (state_ == GroupState::kEnabled || state_ == GroupState::kEnabling) start_stop(GroupState::kDisabled, events);
      break;
    case GroupCommand::Type::kQuickStop:
      pending_enable_ = false;
      events.post(Severity::kInfo, EventCode::kQuickStop, -1);
      if (state_ == GroupState::kEnabled || state_ == GroupState::kEnabling) start_stop(GroupState::kDisabled, events);
      break;
    case GroupCommand::Type::kEStop:
      pending_enable_ = false;
      fault_stop(EventCode::kEStop, -1, 0.0, 0.0, events);
      break;
    case GroupCommand::Type::kFaultReset:
      if (state_ == GroupState::kFault) {
        fault_reset_cycles_ = 3;  // low, high (the rising edge), low
        drive_faulted_.fill(false);
        stale_cycles_.fill(0);
        drive_side_stop_ = false;
        set_state(GroupState::kDisabled, events);
      }
      break;
    case GroupCommand::Type::kJog:
      if (state_ == GroupState::kEnabled && !moving_) {
        params_.program.enabled = false;
        dwelling_ = false;
        if (!jogging_) jog_velocity_.fill(0.0);  // a new jog session: unaddressed axes stand
        jogging_ = true;
        jog_expired_ = false;
        jog_deadline_ = now_ + c.deadline_ns;  // each new jog command refreshes the deadman
        for (Eigen::Index i = 0; i < params_.dof; ++i) {
          if ((c.axis_mask >> i) & 1u) {
            jog_velocity_[i] = std::clamp(c.velocity_rad_s[i], -params_.limits[i].velocity_rad_s, params_.limits[i].velocity_rad_s);
          }
        }
      } else {
        events.post(Severity::kWarning, EventCode::kCommandRejected, -1, static_cast<double>(c.sequence),
                    static_cast<double>(state_));
      }
      break;
    case GroupCommand::Type::kSetGains:
      set_gains(c, events);
      break;
    case GroupCommand::Type::kMove:
      // An operator's move ends the demonstration program. A move starts from rest on the
      // current reference, so one that arrives during a segment waits for its end.
      if (state_ == GroupState::kEnabled && !jogging_) {
        params_.program.enabled = false;
        dwelling_ = false;
        // Unaddressed axes keep their goal: the end of the running move, or where they are.
        std::array<double, drivers::kMaxAxes> target{};
        for (Eigen::Index i = 0; i < params_.dof; ++i) {
          const double keep = moving_ ? motion_.goal()[i] : reference_.position[i];
          target[i] = ((c.axis_mask >> i) & 1u) ? c.target_rad[i] : keep;
        }
        const control::JointLimits limits = control::bounded(axis_limits_, c.velocity_limit_rad_s, c.acceleration_limit_rad_s2, c.jerk_limit_rad_s3);
        if (moving_) {
          pending_move_ = true;
          pending_target_ = target;
          pending_duration_s_ = c.duration_s;
          pending_shape_ = c.shape;
          pending_limits_ = limits;
        } else {
          const control::PlanStatus s = plan_move(now_, target, c.duration_s, c.shape, limits);
          if (s != control::PlanStatus::kOk) reject(c, -static_cast<double>(s), events);
        }
      } else {
        reject(c, static_cast<double>(state_), events);
      }
      break;
    case GroupCommand::Type::kTrajectory:
      start_trajectory(c, events);
      break;
    case GroupCommand::Type::kSetLaw:
      set_law(c, events);
      break;
    case GroupCommand::Type::kShutdown:
      pending_enable_ = false;
      if (state_ == GroupState::kFinished || state_ == GroupState::kShutdown) break;
      if (state_ == GroupState::kEnabled || state_ == GroupState::kStopping) {
        after_stop_ = GroupState::kShutdown;
        moving_ = false;
        dwelling_ = false;
        set_state(GroupState::kStopping, events);
      } else {
        torque_scale_ = 0.0;
        set_state(GroupState::kShutdown, events);
      }
      break;
  }
}

void AxisGroup::read_feedback() noexcept {
  const Eigen::Index n = params_.dof;
  const double omega_c = 2.0 * std::numbers::pi * params_.velocity_filter_hz;
  for (Eigen::Index i = 0; i < n; ++i) {
    const drivers::AxisFeedback& fb = *feedback_[i];
    const double q = fb.position_rad;
    // A non-finite sample never enters the estimate: the last good one is held while
    // check_safety stops the group in this same cycle.
    if (!std::isfinite(q) || !std::isfinite(fb.velocity_rad_s)) continue;
    state_estimate_.position[i] = q;
    // A stale sample is the last one again: nothing new to difference.
    if (!fb.fresh) continue;
    // Filtered difference over the time between the drive's own samples (their DC stamps), so
    // the sample after a late or missed one is not taken for twice the speed: a first-order
    // low-pass, exact for the interval h, on (q − q_prev) / h.
    const std::size_t a = static_cast<std::size_t>(i);
    const rt::Nanos elapsed = fb.sample_time_ns - previous_stamp_[a];
    if (have_previous_[a] && elapsed > 0) {
      const double h = rt::to_seconds(elapsed);
      const double raw = (q - previous_position_[i]) / h;
      state_estimate_.velocity[i] += (1.0 - std::exp(-omega_c * h)) * (raw - state_estimate_.velocity[i]);
    }
    previous_position_[i] = q;
    previous_stamp_[a] = fb.sample_time_ns;
    have_previous_[a] = true;
  }
}

bool AxisGroup::check_safety(const rt::CycleTiming& timing, bool bus_fault, drivers::EventSink& events) noexcept {
  (void)timing;
  bool healthy = true;
  const bool active = state_ != GroupState::kFault && state_ != GroupState::kFinished;
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const drivers::AxisFeedback& fb = *feedback_[i];
    const int axis = static_cast<int>(i);
    if (!std::isfinite(fb.position_rad) || !std::isfinite(fb.velocity_rad_s) || !std::isfinite(fb.torque_nm)) {
      healthy = false;
      if (active) fault_stop(EventCode::kNonFinite, axis, 0.0, 0.0, events);
      continue;
    }
    stale_cycles_[i] = fb.fresh ? 0 : stale_cycles_[i] + 1;
    if (stale_cycles_[i] == params_.stale_limit_cycles && active) {
      fault_stop(EventCode::kFeedbackStale, axis, stale_cycles_[i], params_.stale_limit_cycles, events);
    }
    const DriveState ds = drivers::cia402::decode_state(fb.statusword);
    const bool faulted = ds == DriveState::kFault || ds == DriveState::kFaultReactionActive;
    if (faulted && !drive_faulted_[i] && fault_reset_cycles_ == 0) {
      drive_faulted_[i] = true;
      if (active) fault_stop(EventCode::kDriveFault, axis, fb.statusword, fb.error_code, events);
      else events.post(Severity::kFault, EventCode::kDriveFault, axis, fb.statusword, fb.error_code);
    }
    if (active && (state_ == GroupState::kEnabled || state_ == GroupState::kStopping)) {
      const AxisLimits& lim = params_.limits[i];
      if (fb.position_rad < lim.position_min_rad || fb.position_rad > lim.position_max_rad) {
        fault_stop(EventCode::kPositionLimit, axis, fb.position_rad,
                   fb.position_rad < lim.position_min_rad ? lim.position_min_rad : lim.position_max_rad, events);
      }
      const double err = std::abs(reference_.position[i] - fb.position_rad);
      const double err_limit = lim.following_error_rad + lim.following_error_velocity_gain_s * std::abs(reference_.velocity[i]);
      const bool fault_ramp = state_ == GroupState::kStopping && after_stop_ == GroupState::kFault;
      if (err > err_limit && !fault_ramp) {
        fault_stop(EventCode::kFollowingError, axis, err, err_limit, events);
      } else if (fault_ramp && err > 2.0 * err_limit) {
        drive_side_stop_ = true;  // the law has lost the axis during the stop: the drives take over
      }
      const double speed = std::abs(state_estimate_.velocity[i]);
      if (speed > lim.velocity_fault_rad_s && !fault_ramp) {
        fault_stop(EventCode::kVelocityLimit, axis, speed, lim.velocity_fault_rad_s, events);
      }
    }
  }
  if (bus_fault && active) healthy = false;
  return healthy;
}

control::PlanStatus AxisGroup::plan_move(rt::Nanos start, const std::array<double, drivers::kMaxAxes>& target,
                                         double duration_s, control::MotionShape shape,
                                         const control::JointLimits& limits) noexcept {
  const Eigen::Index n = params_.dof;
  control::JointVector goal(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    goal[i] = std::clamp(target[i], params_.limits[i].position_min_rad, params_.limits[i].position_max_rad);
  }
  const control::PlanStatus s = motion_.plan_move(shape, reference_.position, goal, limits, duration_s);
  if (s != control::PlanStatus::kOk) return s;
  segment_start_ = start;
  moving_ = true;
  dwelling_ = false;
  return s;
}

void AxisGroup::start_trajectory(const GroupCommand& c, drivers::EventSink& events) noexcept {
  // Like a move: from rest on the current reference, so not while a motion or a jog runs.
  if (state_ != GroupState::kEnabled || jogging_ || moving_ || c.waypoint_count == 0 ||
      c.waypoint_count > GroupCommand::kMaxWaypoints) {
    reject(c, static_cast<double>(state_), events);
    return;
  }
  const control::PlanStatus s = plan_trajectory(c, reference_.position, axis_limits_, motion_);
  if (s != control::PlanStatus::kOk) {
    reject(c, -static_cast<double>(s), events);
    return;
  }
  params_.program.enabled = false;  // an operator's motion ends the demonstration program
  segment_start_ = now_;
  moving_ = true;
  dwelling_ = false;
}

void AxisGroup::set_law(const GroupCommand& c, drivers::EventSink& events) noexcept {
  if (state_ != GroupState::kDisabled || c.law_index >= laws_.size()) {
    reject(c, static_cast<double>(state_), events);
    return;
  }
  active_law_ = c.law_index;
  law_ = laws_[active_law_].law.get();
  law_->reset(state_estimate_);
}

void AxisGroup::step_program(const rt::CycleTiming& timing, drivers::EventSink& events) noexcept {
  const ProgramParams& p = params_.program;
  if (moving_) {
    if (rt::to_seconds(timing.t_k - segment_start_) >= motion_.duration()) {
      motion_.sample(motion_.duration(), reference_);  // exactly on the goal, at rest
      moving_ = false;
      events.post(Severity::kInfo, EventCode::kMotionDone, -1, static_cast<double>(next_waypoint_));
      if (pending_move_) {
        pending_move_ = false;
        if (plan_move(timing.t_k, pending_target_, pending_duration_s_, pending_shape_, pending_limits_) !=
            control::PlanStatus::kOk) {
          events.post(Severity::kWarning, EventCode::kCommandRejected, -1, 0.0, 0.0);
        }
      } else if (p.enabled) {
        dwelling_ = true;
        dwell_end_ = timing.t_k + rt::from_seconds(p.dwell_s);
      }
    }
    return;
  }
  if (!p.enabled || p.waypoint_count == 0) return;
  if (dwelling_ && timing.t_k < dwell_end_) return;
  dwelling_ = false;
  if (next_waypoint_ >= p.waypoint_count) {
    if (!p.repeat) return;
    next_waypoint_ = 0;
  }
  plan_move(timing.t_k, p.waypoints[next_waypoint_], p.move_time_s, control::MotionShape::kQuintic, axis_limits_);
  ++next_waypoint_;
}

bool AxisGroup::ramp_to_standstill(double dt) noexcept {
  bool still = true;
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    double& v = reference_.velocity[i];
    const double dv = params_.limits[i].acceleration_rad_s2 * dt;
    const double v_next = std::abs(v) <= dv ? 0.0 : v - std::copysign(dv, v);
    reference_.acceleration[i] = (v_next - v) / dt;
    reference_.position[i] += 0.5 * (v + v_next) * dt;
    v = v_next;
    still = still && v == 0.0;
  }
  return still;
}

void AxisGroup::set_gains(const GroupCommand& c, drivers::EventSink& events) noexcept {
  auto* pid = dynamic_cast<control::PidController*>(law_);  // no allocation; set-gains is PID's
  if (pid == nullptr) {
    events.post(Severity::kWarning, EventCode::kCommandRejected, -1, static_cast<double>(c.sequence),
                static_cast<double>(state_));
    return;
  }
  control::PidConfig cfg = pid->config();
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    if ((c.axis_mask >> i) & 1u) {
      cfg.axis[i].kp = c.gains.kp;
      cfg.axis[i].ki = c.gains.ki;
      cfg.axis[i].kd = c.gains.kd;
      cfg.axis[i].kaw = c.gains.kaw;
    }
  }
  pid->set_gains(cfg);
}

void AxisGroup::step_jog(const rt::CycleTiming& timing, drivers::EventSink& events) noexcept {
  const double dt = rt::to_seconds(timing.period_ns);
  if (!jog_expired_ && timing.t_k >= jog_deadline_) {
    // docs/faults.md row 13: the streaming client went quiet; ramp to zero and report.
    jog_expired_ = true;
    jog_velocity_.fill(0.0);
    events.post(Severity::kWarning, EventCode::kCommandDeadline, -1, rt::to_seconds(timing.t_k - jog_deadline_));
  }
  bool still = true;
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const AxisLimits& lim = params_.limits[i];
    double& v = reference_.velocity[i];
    const double dv = lim.acceleration_rad_s2 * dt;
    const double v_next = v + std::clamp(jog_velocity_[i] - v, -dv, dv);
    reference_.acceleration[i] = (v_next - v) / dt;
    reference_.position[i] += 0.5 * (v + v_next) * dt;
    v = v_next;
    // A jog stops at the soft limits, with the deceleration the axis can give.
    const double braking = v * v / (2.0 * lim.acceleration_rad_s2);
    if ((v > 0.0 && reference_.position[i] + braking >= lim.position_max_rad) ||
        (v < 0.0 && reference_.position[i] - braking <= lim.position_min_rad)) {
      jog_velocity_[i] = 0.0;
    }
    still = still && v == 0.0 && jog_velocity_[i] == 0.0;
  }
  if (still && jog_expired_) jogging_ = false;
}

void AxisGroup::update_reference(const rt::CycleTiming& timing, drivers::EventSink& events) noexcept {
  const double dt = rt::to_seconds(timing.period_ns);
  switch (state_) {
    case GroupState::kEnabled:
      if (jogging_) {
        step_jog(timing, events);
        break;
      }
      step_program(timing, events);
      if (moving_) {
        motion_.sample(rt::to_seconds(timing.t_k - segment_start_), reference_);
      } else {
        reference_.velocity.setZero();
        reference_.acceleration.setZero();
      }
      break;
    case GroupState::kStopping:
      if (ramp_to_standstill(dt)) {
        if (after_stop_ == GroupState::kShutdown) {
          torque_scale_ = 1.0;
        }
        set_state(after_stop_, events);
      }
      break;
    case GroupState::kShutdown:
      reference_.velocity.setZero();
      reference_.acceleration.setZero();
      break;
    default:
      // Not tracking: the reference follows the measurement so that enabling is bumpless.
      reference_.position = state_estimate_.position;
      reference_.velocity.setZero();
      reference_.acceleration.setZero();
      break;
  }
}

void AxisGroup::compute_torque(const rt::CycleTiming& timing, drivers::EventSink& events) noexcept {
  // While enabling the law already runs on reference = measurement (its output is the holding
  // torque), so the drives take over the load bumplessly when their brakes open.
  const bool controlling = state_ == GroupState::kEnabling || state_ == GroupState::kEnabled ||
                           (state_ == GroupState::kStopping && !drive_side_stop_) ||
                           (state_ == GroupState::kShutdown && torque_scale_ > 0.0);
  if (!controlling) {
    tau_.setZero();
    return;
  }
  const control::LawStatus status = law_->update(reference_, state_estimate_, rt::to_seconds(timing.period_ns), tau_);
  if (status == control::LawStatus::kNonFinite || !tau_.allFinite()) {
    tau_.setZero();
    fault_stop(EventCode::kNonFinite, -1, 0.0, 0.0, events);
    return;
  }
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const bool at_limit = std::abs(tau_[i]) >= torque_limit_[i];
    if (at_limit && !saturated_[i]) {
      events.post(Severity::kWarning, EventCode::kTorqueSaturated, static_cast<int>(i), tau_[i], torque_limit_[i]);
    }
    saturated_[i] = at_limit;
  }
  control::clip_torque(tau_, torque_limit_);  // the law clips too; this is the group's own guard
  if (state_ == GroupState::kShutdown) {
    tau_ *= torque_scale_;
    const double step = rt::to_seconds(timing.period_ns) / std::max(params_.shutdown_torque_ramp_s, 1e-6);
    torque_scale_ = std::max(0.0, torque_scale_ - step);
  }
}

bool AxisGroup::all_axes_in(DriveState s) const noexcept {
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    if (drivers::cia402::decode_state(feedback_[i]->statusword) != s) return false;
  }
  return true;
}

void AxisGroup::write_commands(const rt::CycleTiming& timing) noexcept {
  (void)timing;
  Goal goal = Goal::kDisabled;
  switch (state_) {
    case GroupState::kEnabling:
    case GroupState::kEnabled:
      goal = Goal::kEnabled;
      break;
    case GroupState::kStopping:
      goal = drive_side_stop_ ? Goal::kQuickStop : Goal::kEnabled;
      break;
    case GroupState::kShutdown:
      goal = torque_scale_ > 0.0 ? Goal::kEnabled : Goal::kDisabled;
      break;
    default:
      goal = Goal::kDisabled;
      break;
  }
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    drivers::AxisCommand& cmd = *command_[i];
    const DriveState ds = drivers::cia402::decode_state(feedback_[i]->statusword);
    std::uint16_t cw = drivers::cia402::next_controlword(ds, goal);
    if (fault_reset_cycles_ > 0 && ds == DriveState::kFault) {
      cw = fault_reset_cycles_ == 2 ? drivers::cia402::controlword::kFaultReset : drivers::cia402::controlword::kDisableVoltage;
    }
    cmd.controlword = cw;
    cmd.mode = drivers::OperatingMode::kCyclicSyncTorque;
    // Last guard before the bus: nothing non-finite ever reaches a drive. A bad torque becomes
    // zero, a bad target the measured position (hold).
    const double hold = std::isfinite(state_estimate_.position[i]) ? state_estimate_.position[i] : 0.0;
    cmd.target_torque_nm = std::isfinite(tau_[i]) ? tau_[i] : 0.0;  // applied only in Operation Enabled
    cmd.target_position_rad = std::isfinite(reference_.position[i]) ? reference_.position[i] : hold;
    cmd.target_velocity_rad_s = std::isfinite(reference_.velocity[i]) ? reference_.velocity[i] : 0.0;
  }
  if (fault_reset_cycles_ > 0) --fault_reset_cycles_;
}

void AxisGroup::cycle(const rt::CycleTiming& timing, bool bus_fault, drivers::EventSink& events) noexcept {
  now_ = timing.t_k;
  read_feedback();
  check_safety(timing, bus_fault, events);
  if (bus_fault && state_ != GroupState::kFault && state_ != GroupState::kFinished && state_ != GroupState::kShutdown) {
    start_stop(GroupState::kFault, events);
  }
  if (timing.overrun_limit_reached) {
    fault_stop(EventCode::kOverrunLimit, -1, timing.consecutive_overruns, timing.overrun_limit, events);
  }

  switch (state_) {
    case GroupState::kDisabled:
      if (pending_enable_ && fault_reset_cycles_ == 0) {
        pending_enable_ = false;
        law_->reset(state_estimate_);
        set_state(GroupState::kEnabling, events);
      }
      break;
    case GroupState::kEnabling:
      if (all_axes_in(DriveState::kOperationEnabled)) {
        reference_.position = state_estimate_.position;
        reference_.velocity.setZero();
        reference_.acceleration.setZero();
        set_state(GroupState::kEnabled, events);
      } else if (timing.t_k - state_since_ > params_.enable_timeout_ns) {
        fault_stop(EventCode::kDriveFault, -1, 0.0, 0.0, events);
      }
      break;
    case GroupState::kShutdown:
      if (torque_scale_ <= 0.0 &&
          (all_axes_in(DriveState::kSwitchOnDisabled) || timing.t_k - state_since_ > params_.disable_timeout_ns)) {
        set_state(GroupState::kFinished, events);
      }
      break;
    default:
      break;
  }

  update_reference(timing, events);
  if (state_ == GroupState::kEnabled) {
    for (Eigen::Index i = 0; i < params_.dof; ++i) {
      const double e = reference_.position[i] - state_estimate_.position[i];
      error_sq_sum_[i] += e * e;
      max_following_error_ = std::max(max_following_error_, std::abs(e));
    }
    ++tracked_cycles_;
  }
  compute_torque(timing, events);
  write_commands(timing);
}

void AxisGroup::fill_sample(const rt::CycleTiming& timing, CycleSample& s) const noexcept {
  s.cycle = timing.cycle;
  s.t_k = timing.t_k;
  s.wake_latency_ns = timing.actual_wake - timing.planned_wake;
  s.group = params_.index;
  s.state = state_;
  s.axis_count = static_cast<std::uint8_t>(params_.dof);
  s.law = static_cast<std::uint8_t>(active_law_);
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    s.position_rad[i] = state_estimate_.position[i];
    s.velocity_rad_s[i] = state_estimate_.velocity[i];
    s.torque_nm[i] = command_[i]->target_torque_nm;
    s.reference_rad[i] = reference_.position[i];
    s.reference_velocity_rad_s[i] = reference_.velocity[i];
    s.following_error_rad[i] = reference_.position[i] - state_estimate_.position[i];
    s.statusword[i] = feedback_[i]->statusword;
    s.mode[i] = command_[i]->mode;
  }
}

double AxisGroup::rms_error(std::size_t axis) const noexcept {
  if (tracked_cycles_ == 0 || axis >= static_cast<std::size_t>(params_.dof)) return 0.0;
  return std::sqrt(error_sq_sum_[axis] / static_cast<double>(tracked_cycles_));
}

}  // namespace motion::daemon
