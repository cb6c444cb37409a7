#include "daemon/cycle/axis_group.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "daemon/cycle/measured_torque.hpp"
#include "drivers/cia402/drive_state.hpp"

namespace motion::daemon {

using drivers::cia402::DriveState;
using drivers::cia402::Goal;
using rt::EventCode;
using rt::Severity;

AxisGroup::AxisGroup(const GroupParams& params, LawBundle law)
    : params_(params),
      safety_(params_),
      reference_(params_),
      writer_(params_),
      velocity_(params_.dof, params_.velocity_filter_hz, rt::to_seconds(params_.period_ns)) {
  add_law(std::move(law));
  law_ = laws_.front().law.get();
  const Eigen::Index n = params_.dof;
  state_estimate_.resize(n);
  tau_.setZero(n);
  measured_wrench_.setZero(control::kMaxTaskDim);
  torque_limit_.setZero(n);
  for (Eigen::Index i = 0; i < n; ++i) torque_limit_[i] = params_.limits[static_cast<std::size_t>(i)].torque_nm;
  pending_enable_ = params_.program.enabled && params_.program.auto_enable;
}

void AxisGroup::add_law(LawBundle law) {
  if (!law.law) throw std::invalid_argument("group '" + params_.name + "': no control law");
  if (law.law->dof() != params_.dof) throw std::invalid_argument("group '" + params_.name + "': law and group differ in size");
  laws_.push_back(std::move(law));
}

void AxisGroup::set_kinematics(std::unique_ptr<control::Kinematics> kinematics) {
  if (!kinematics) return;
  if (kinematics->dof() != params_.dof) {
    throw std::invalid_argument("group '" + params_.name + "': kinematics and group differ in size");
  }
  kinematics_ = std::move(kinematics);
  cartesian_ = std::make_unique<CartesianPath>(*kinematics_);
  const ProgramParams& p = params_.program;
  if (p.enabled && p.circle.enabled) {
    control::JointVector seed(params_.dof);
    for (Eigen::Index i = 0; i < params_.dof; ++i) seed[i] = p.waypoints[0][static_cast<std::size_t>(i)];
    cartesian_->prepare_circle(p.circle, seed);
  }
  reference_.set_cartesian(cartesian_.get());
}

void AxisGroup::bind(std::size_t i, const drivers::AxisFeedback* feedback, drivers::AxisCommand* command) {
  if (i >= static_cast<std::size_t>(params_.dof)) throw std::out_of_range("group axis index");
  feedback_[i] = feedback;
  command_[i] = command;
}

void AxisGroup::reject(const GroupCommand& c, double why, rt::EventSink& events) noexcept {
  events.post(Severity::kWarning, EventCode::kCommandRejected, -1, static_cast<double>(c.sequence), why);
}

void AxisGroup::set_state(GroupState next, rt::EventSink& events) noexcept {
  if (next == state_) return;
  events.post(next == GroupState::kFault ? Severity::kWarning : Severity::kInfo, EventCode::kStateChange, -1,
              static_cast<double>(next), static_cast<double>(state_));
  state_ = next;
  state_since_ = now_;
}

void AxisGroup::start_stop(GroupState after, rt::EventSink& events) noexcept {
  reference_.stop();
  stop_ramp_done_ = false;
  // A stop that ends in a fault must not be softened into a plain stop by a later request.
  if (state_ == GroupState::kStopping && after_stop_ == GroupState::kFault) after = GroupState::kFault;
  after_stop_ = after;
  const bool tracking = state_ == GroupState::kEnabled || state_ == GroupState::kStopping;
  set_state(tracking ? GroupState::kStopping : after, events);
}

void AxisGroup::fault_stop(const FaultFinding& f, rt::EventSink& events) noexcept {
  events.post(Severity::kFault, f.code, f.axis, f.value, f.limit);
  if (f.reaction == FaultReaction::kDriveStop) drive_side_stop_ = true;
  if (f.reaction == FaultReaction::kReport) return;
  if (state_ == GroupState::kFault || state_ == GroupState::kFinished) return;
  if (state_ == GroupState::kShutdown) return;  // already stopping for good
  start_stop(GroupState::kFault, events);
}

GroupSituation AxisGroup::situation() const noexcept {
  GroupSituation s;
  s.active = state_ != GroupState::kFault && state_ != GroupState::kFinished;
  s.tracking = state_ == GroupState::kEnabled || state_ == GroupState::kStopping;
  s.fault_ramp = state_ == GroupState::kStopping && after_stop_ == GroupState::kFault;
  s.resetting = writer_.resetting();
  return s;
}

void AxisGroup::act_on(const SafetyReport& report, rt::EventSink& events) noexcept {
  for (std::size_t k = 0; k < report.count; ++k) fault_stop(report.faults[k], events);
  if (report.drives_take_over) drive_side_stop_ = true;  // the law has lost the axis during the stop
  if (report.bus_stop && state_ != GroupState::kFault && state_ != GroupState::kFinished &&
      state_ != GroupState::kShutdown) {
    start_stop(GroupState::kFault, events);
  }
  if (report.overrun_stop) fault_stop(report.overrun, events);
}

void AxisGroup::apply(const GroupCommand& c, rt::Nanos t_k, rt::EventSink& events) noexcept {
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
      fault_stop(SafetyMonitor::estop(), events);
      break;
    case GroupCommand::Type::kFaultReset:
      if (state_ == GroupState::kFault) {
        writer_.request_fault_reset();
        safety_.reset();
        drive_side_stop_ = false;
        set_state(GroupState::kDisabled, events);
      }
      break;
    case GroupCommand::Type::kJog:
    case GroupCommand::Type::kMove:
    case GroupCommand::Type::kTrajectory:
    case GroupCommand::Type::kCartesianMove:
    case GroupCommand::Type::kExcitation:
      motion_command(c, events);
      break;
    case GroupCommand::Type::kSetGains:
      set_gains(c, events);
      break;
    case GroupCommand::Type::kSetLaw:
      set_law(c, events);
      break;
    case GroupCommand::Type::kImpedanceGains:
    case GroupCommand::Type::kForceTarget:
    case GroupCommand::Type::kForceClear:
      impedance_command(c, events);
      break;
    case GroupCommand::Type::kShutdown:
      pending_enable_ = false;
      if (state_ == GroupState::kFinished || state_ == GroupState::kShutdown) break;
      if (state_ == GroupState::kEnabled || state_ == GroupState::kStopping) {
        after_stop_ = GroupState::kShutdown;
        reference_.stop();
        stop_ramp_done_ = false;
        set_state(GroupState::kStopping, events);
      } else {
        torque_scale_ = 0.0;
        set_state(GroupState::kShutdown, events);
      }
      break;
  }
}

void AxisGroup::motion_command(const GroupCommand& c, rt::EventSink& events) noexcept {
  if (state_ != GroupState::kEnabled) {
    reject(c, static_cast<double>(state_), events);
    return;
  }
  control::PlanStatus status = control::PlanStatus::kOk;
  CommandResult result = CommandResult::kAccepted;
  switch (c.type) {
    case GroupCommand::Type::kJog: result = reference_.jog(c, now_); break;
    case GroupCommand::Type::kMove: result = reference_.move(c, now_, status); break;
    case GroupCommand::Type::kTrajectory: result = reference_.trajectory(c, now_, status); break;
    case GroupCommand::Type::kCartesianMove: {
      control::KinematicsStatus k = control::KinematicsStatus::kOk;
      result = reference_.cartesian_move(c, now_, k);
      // −100 − status: the kinematics refused the line (a plan failure is −status).
      if (result == CommandResult::kPlanFailed) {
        reject(c, -100.0 - static_cast<double>(k), events);
        return;
      }
      break;
    }
    case GroupCommand::Type::kExcitation: result = reference_.excitation(c, now_, status); break;
    default: return;
  }
  // A rejection says why: the group's state when the source is busy, −status when planning failed.
  if (result == CommandResult::kBusy) reject(c, static_cast<double>(state_), events);
  if (result == CommandResult::kPlanFailed) reject(c, -static_cast<double>(status), events);
}

void AxisGroup::read_feedback() noexcept {
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const auto a = static_cast<std::size_t>(i);
    const drivers::AxisFeedback& fb = *feedback_[a];
    // A non-finite sample never enters the estimate: the last good one is held while the
    // safety monitor stops the group in this same cycle.
    if (!std::isfinite(fb.position_rad) || !std::isfinite(fb.velocity_rad_s)) continue;
    state_estimate_.position[i] = fb.position_rad;
    // A stale sample is the last one again: nothing new to difference. A fresh one is
    // differenced over the time between the drive's own samples (their DC stamps).
    if (!fb.fresh) continue;
    velocity_.update(i, fb.position_rad, rt::to_seconds(fb.sample_time_ns - previous_stamp_[a]));
    previous_stamp_[a] = fb.sample_time_ns;
    state_estimate_.velocity[i] = velocity_.velocity()[i];
  }
}

bool AxisGroup::all_feedback_fresh() const noexcept {
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    if (!feedback_[static_cast<std::size_t>(i)]->fresh) return false;
  }
  return true;
}

bool AxisGroup::all_axes_in(DriveState s) const noexcept {
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    if (drivers::cia402::decode_state(feedback_[static_cast<std::size_t>(i)]->statusword) != s) return false;
  }
  return true;
}

void AxisGroup::sequence(const rt::CycleTiming& timing, rt::EventSink& events) noexcept {
  switch (state_) {
    case GroupState::kDisabled:
      // The program's own enable waits for every drive to report (an EtherCAT segment reaches
      // OP some cycles into the run): the law starts from measured positions, never defaults.
      if (pending_enable_ && !writer_.resetting() && all_feedback_fresh()) {
        pending_enable_ = false;
        law_->reset(state_estimate_);
        set_state(GroupState::kEnabling, events);
      }
      break;
    case GroupState::kEnabling:
      if (all_axes_in(DriveState::kOperationEnabled)) {
        reference_.start_from(state_estimate_);
        set_state(GroupState::kEnabled, events);
      } else if (timing.t_k - state_since_ > params_.enable_timeout_ns) {
        fault_stop(SafetyMonitor::enable_timeout(), events);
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
}

void AxisGroup::update_reference(const rt::CycleTiming& timing, rt::EventSink& events) noexcept {
  switch (state_) {
    case GroupState::kEnabled:
      // The cycle that enables tracks the measured state itself; the sources move on from the next.
      if (state_since_ != timing.t_k) reference_.step(timing, events);
      break;
    case GroupState::kStopping:
      // The drives are let go once the reference and the law's own delayed path are at rest.
      // While the law's path settles the reference holds (no source may start anew).
      if (stop_ramp_done_) reference_.hold_still();
      else stop_ramp_done_ = reference_.step(timing, events).ramp_done;
      if (stop_ramp_done_ && law_at_rest()) {
        stop_ramp_done_ = false;
        if (after_stop_ == GroupState::kShutdown) torque_scale_ = 1.0;
        set_state(after_stop_, events);
      }
      break;
    case GroupState::kShutdown:
      reference_.hold_still();
      break;
    default:
      // Not tracking: the reference is the measurement, so that enabling is bumpless.
      reference_.follow(state_estimate_);
      break;
  }
}

void AxisGroup::compute_torque(const rt::CycleTiming& timing, rt::EventSink& events) noexcept {
  // While enabling the law already runs on reference = measurement (its output is the holding
  // torque), so the drives take over the load bumplessly when their brakes open.
  const bool controlling = state_ == GroupState::kEnabling || state_ == GroupState::kEnabled ||
                           (state_ == GroupState::kStopping && !drive_side_stop_) ||
                           (state_ == GroupState::kShutdown && torque_scale_ > 0.0);
  controlling_ = controlling;
  if (!controlling) {
    tau_.setZero();
    return;
  }
  const double dt = rt::to_seconds(timing.period_ns);
  feed_law();
  const control::LawStatus status = law_->update(reference_.reference(), state_estimate_, dt, tau_);
  if (status == control::LawStatus::kNonFinite || !tau_.allFinite()) {
    tau_.setZero();
    fault_stop(SafetyMonitor::law_output_non_finite(), events);
    return;
  }
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const auto a = static_cast<std::size_t>(i);
    const bool at_limit = std::abs(tau_[i]) >= torque_limit_[i];
    if (at_limit && !saturated_[a]) {
      events.post(Severity::kWarning, EventCode::kTorqueSaturated, static_cast<int>(i), tau_[i], torque_limit_[i]);
    }
    saturated_[a] = at_limit;
  }
  control::saturate(tau_, torque_limit_);  // the law clips too; this is the group's own guard
  if (state_ == GroupState::kShutdown) {
    tau_ *= torque_scale_;
    torque_scale_ = std::max(0.0, torque_scale_ - dt / std::max(params_.shutdown_torque_ramp_s, 1e-6));
  }
}

Goal AxisGroup::drive_goal() const noexcept {
  switch (state_) {
    case GroupState::kEnabling:
    case GroupState::kEnabled: return Goal::kEnabled;
    case GroupState::kStopping: return drive_side_stop_ ? Goal::kQuickStop : Goal::kEnabled;
    case GroupState::kShutdown: return torque_scale_ > 0.0 ? Goal::kEnabled : Goal::kDisabled;
    default: return Goal::kDisabled;
  }
}

void AxisGroup::cycle(const rt::CycleTiming& timing, bool bus_fault, rt::EventSink& events) noexcept {
  now_ = timing.t_k;
  read_feedback();
  const CycleFacts facts{bus_fault, timing.overrun_limit_reached, timing.consecutive_overruns, timing.overrun_limit};
  // The tool point of the measured joints (closed form for the delta-3, the chain's FK else).
  tcp_valid_ = kinematics_ != nullptr && kinematics_->forward(state_estimate_.position, tcp_) == control::KinematicsStatus::kOk;
  safety_.check(situation(), facts, feedback_, tracked_reference(), state_estimate_.velocity, report_);
  act_on(report_, events);
  sequence(timing, events);
  update_reference(timing, events);
  if (state_ == GroupState::kEnabled) {
    const control::JointReference& ref = tracked_reference();
    for (Eigen::Index i = 0; i < params_.dof; ++i) {
      const double e = ref.position[i] - state_estimate_.position[i];
      error_sq_sum_[static_cast<std::size_t>(i)] += e * e;
      max_following_error_ = std::max(max_following_error_, std::abs(e));
    }
    ++tracked_cycles_;
  }
  compute_torque(timing, events);
  writer_.write({drive_goal(), &position_target(), &tau_, &state_estimate_.position}, feedback_, command_);
}

void AxisGroup::fill_sample(const rt::CycleTiming& timing, CycleSample& s) const noexcept {
  const control::JointReference& ref = reference_.reference();
  s.cycle = timing.cycle;
  s.t_k = timing.t_k;
  s.wake_latency_ns = timing.actual_wake - timing.planned_wake;
  s.group = params_.index;
  s.state = state_;
  s.axis_count = static_cast<std::uint8_t>(params_.dof);
  s.law = static_cast<std::uint8_t>(active_law_);
  s.source = reference_.source();
  s.tcp_valid = tcp_valid_;
  fill_tool_sample(s);
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const auto a = static_cast<std::size_t>(i);
    s.position_rad[a] = state_estimate_.position[i];
    s.velocity_rad_s[a] = state_estimate_.velocity[i];
    s.torque_nm[a] = command_[a]->target_torque_nm;
    s.torque_measured_nm[a] = measured_torque(*feedback_[a]);
    s.reference_rad[a] = ref.position[i];
    s.reference_velocity_rad_s[a] = ref.velocity[i];
    s.following_error_rad[a] = tracked_reference().position[i] - state_estimate_.position[i];
    s.statusword[a] = feedback_[a]->statusword;
    s.mode[a] = command_[a]->mode;
  }
}

double AxisGroup::rms_error(std::size_t axis) const noexcept {
  if (tracked_cycles_ == 0 || axis >= static_cast<std::size_t>(params_.dof)) return 0.0;
  return std::sqrt(error_sq_sum_[axis] / static_cast<double>(tracked_cycles_));
}

}  // namespace motion::daemon
