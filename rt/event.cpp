#include "rt/event.hpp"

namespace motion::rt {

const char* event_name(EventCode code) noexcept {
  switch (code) {
    case EventCode::kStateChange: return "state_change";
    case EventCode::kDriveFault: return "drive_fault";
    case EventCode::kEmergency: return "emergency";
    case EventCode::kHeartbeatLost: return "heartbeat_lost";
    case EventCode::kFeedbackStale: return "feedback_stale";
    case EventCode::kFrameError: return "frame_error";
    case EventCode::kBusErrorPassive: return "bus_error_passive";
    case EventCode::kBusOff: return "bus_off";
    case EventCode::kOverrun: return "overrun";
    case EventCode::kOverrunLimit: return "overrun_limit";
    case EventCode::kFollowingError: return "following_error";
    case EventCode::kNonFinite: return "non_finite";
    case EventCode::kPositionLimit: return "position_limit";
    case EventCode::kVelocityLimit: return "velocity_limit";
    case EventCode::kTorqueSaturated: return "torque_saturated";
    case EventCode::kCommandDeadline: return "command_deadline";
    case EventCode::kQuickStop: return "quick_stop";
    case EventCode::kEStop: return "e_stop";
    case EventCode::kCommandRejected: return "command_rejected";
    case EventCode::kMotionDone: return "motion_done";
    case EventCode::kWorkingCounter: return "working_counter";
    case EventCode::kFrameLost: return "frame_lost";
    case EventCode::kSlaveStateChange: return "slave_state_change";
    case EventCode::kLinkDown: return "link_down";
    case EventCode::kDcPhaseError: return "dc_phase_error";
  }
  return "unknown";
}

const char* severity_name(Severity severity) noexcept {
  switch (severity) {
    case Severity::kInfo: return "info";
    case Severity::kWarning: return "warning";
    case Severity::kFault: return "fault";
  }
  return "unknown";
}

}  // namespace motion::rt
