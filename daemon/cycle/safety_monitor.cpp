#include "daemon/cycle/safety_monitor.hpp"

#include <cmath>

#include "drivers/cia402/drive_state.hpp"

namespace motion::daemon {

using drivers::cia402::DriveState;
using rt::EventCode;

FaultReaction SafetyMonitor::reaction(EventCode code) noexcept {
  switch (code) {
    // The feedback itself is bad or beyond what the law was made for: the law cannot be
    // trusted to stop the axis, so the drives do while the reference ramps down.
    case EventCode::kNonFinite:
    case EventCode::kFeedbackStale:
    case EventCode::kPositionLimit:
    case EventCode::kVelocityLimit: return FaultReaction::kDriveStop;
    default: return FaultReaction::kGroupStop;
  }
}

FaultFinding SafetyMonitor::law_output_non_finite() noexcept { return finding(EventCode::kNonFinite, -1, 0.0, 0.0); }

FaultFinding SafetyMonitor::enable_timeout() noexcept { return finding(EventCode::kDriveFault, -1, 0.0, 0.0); }

FaultFinding SafetyMonitor::estop() noexcept { return finding(EventCode::kEStop, -1, 0.0, 0.0); }

void SafetyMonitor::reset() noexcept {
  drive_faulted_.fill(false);
  stale_cycles_.fill(0);
}

void SafetyMonitor::check(const GroupSituation& where, const CycleFacts& facts,
                          const std::array<const drivers::AxisFeedback*, rt::kMaxAxes>& feedback,
                          const control::JointReference& reference, const control::JointVector& velocity_rad_s,
                          SafetyReport& out) noexcept {
  out.count = 0;
  out.drives_take_over = false;
  GroupSituation now = where;
  // A stop changes where the group is for the axes checked after it: a tracking group is then
  // ramping down after a fault (no second stop for the following error), a group that was not
  // tracking is latched at once.
  const auto stop = [&](const FaultFinding& f) {
    out.add(f);
    if (f.reaction != FaultReaction::kReport && now.active) now.fault_ramp = now.tracking;
  };
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const auto a = static_cast<std::size_t>(i);
    const drivers::AxisFeedback& fb = *feedback[a];
    const int axis = static_cast<int>(i);
    if (!std::isfinite(fb.position_rad) || !std::isfinite(fb.velocity_rad_s) || !std::isfinite(fb.torque_nm)) {
      if (now.active) stop(finding(EventCode::kNonFinite, axis, 0.0, 0.0));
      continue;
    }
    // Stale means a drive that reported stopped reporting. Before its first sample the bus is
    // still bringing it up (an EtherCAT segment reaches OP some cycles into the run) and its
    // own start-up deadlines judge it; the group does not enable before then either.
    reported_[a] = reported_[a] || fb.fresh;
    stale_cycles_[a] = fb.fresh || !reported_[a] ? 0 : stale_cycles_[a] + 1;
    if (stale_cycles_[a] == params_.stale_limit_cycles && now.active) {
      stop(finding(EventCode::kFeedbackStale, axis, stale_cycles_[a], params_.stale_limit_cycles));
    }
    const DriveState ds = drivers::cia402::decode_state(fb.statusword);
    const bool faulted = ds == DriveState::kFault || ds == DriveState::kFaultReactionActive;
    if (faulted && !drive_faulted_[a] && !now.resetting) {
      drive_faulted_[a] = true;
      FaultFinding f = finding(EventCode::kDriveFault, axis, fb.statusword, fb.error_code);
      if (!now.active) f.reaction = FaultReaction::kReport;
      stop(f);
    }
    if (!now.active || !now.tracking) continue;
    const AxisLimits& lim = params_.limits[a];
    if (fb.position_rad < lim.position_min_rad || fb.position_rad > lim.position_max_rad) {
      stop(finding(EventCode::kPositionLimit, axis, fb.position_rad,
                   fb.position_rad < lim.position_min_rad ? lim.position_min_rad : lim.position_max_rad));
    }
    const double err = std::abs(reference.position[i] - fb.position_rad);
    const double err_limit = lim.following_error_rad + lim.following_error_velocity_gain_s * std::abs(reference.velocity[i]);
    if (err > err_limit && !now.fault_ramp) {
      stop(finding(EventCode::kFollowingError, axis, err, err_limit));
    } else if (now.fault_ramp && err > 2.0 * err_limit) {
      out.drives_take_over = true;
    }
    const double speed = std::abs(velocity_rad_s[i]);
    if (speed > lim.velocity_fault_rad_s && !now.fault_ramp) {
      stop(finding(EventCode::kVelocityLimit, axis, speed, lim.velocity_fault_rad_s));
    }
  }
  out.bus_stop = facts.bus_fault;
  out.overrun_stop = facts.overrun_limit_reached;
  if (out.overrun_stop) {
    out.overrun = finding(EventCode::kOverrunLimit, -1, facts.consecutive_overruns, facts.overrun_limit);
  }
}

}  // namespace motion::daemon
