#include "dds/command_types.hpp"
#include "dds/telemetry_types.hpp"

namespace motion::dds {

const char* group_state_name(GroupState state) noexcept {
  switch (state) {
    case GroupState::kDisabled: return "disabled";
    case GroupState::kEnabling: return "enabling";
    case GroupState::kEnabled: return "enabled";
    case GroupState::kMoving: return "moving";
    case GroupState::kStopping: return "stopping";
    case GroupState::kFault: return "fault";
  }
  return "unknown";
}

const char* identification_phase_name(IdentificationPhase phase) noexcept {
  switch (phase) {
    case IdentificationPhase::kNone: return "none";
    case IdentificationPhase::kDesigning: return "designing";
    case IdentificationPhase::kExciting: return "exciting";
    case IdentificationPhase::kFitting: return "fitting";
    case IdentificationPhase::kDone: return "done";
    case IdentificationPhase::kFailed: return "failed";
  }
  return "unknown";
}

const char* command_kind_name(CommandKind kind) noexcept {
  switch (kind) {
    case CommandKind::kEnable: return "enable";
    case CommandKind::kDisable: return "disable";
    case CommandKind::kQuickStop: return "quick-stop";
    case CommandKind::kFaultReset: return "fault-reset";
    case CommandKind::kMove: return "move";
    case CommandKind::kTrajectory: return "trajectory";
    case CommandKind::kJog: return "jog";
    case CommandKind::kSetGains: return "set-gains";
    case CommandKind::kSetLaw: return "set-law";
    case CommandKind::kMoveCartesian: return "move-cartesian";
    case CommandKind::kImpedanceGains: return "impedance-set";
    case CommandKind::kForceTarget: return "force";
    case CommandKind::kForceClear: return "force-clear";
    case CommandKind::kIdentify: return "identify";
  }
  return "unknown";
}

const char* reject_reason_name(RejectReason reason) noexcept {
  switch (reason) {
    case RejectReason::kNone: return "accepted";
    case RejectReason::kNonFinite: return "non_finite";
    case RejectReason::kOutOfLimits: return "out_of_limits";
    case RejectReason::kUnknownAxis: return "unknown_axis";
    case RejectReason::kWrongState: return "wrong_state";
    case RejectReason::kStaleSequence: return "stale_sequence";
    case RejectReason::kMalformed: return "malformed";
    case RejectReason::kBusy: return "busy";
  }
  return "unknown";
}

}  // namespace motion::dds
