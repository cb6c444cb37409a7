#include "drivers/cia402/drive_state.hpp"

namespace motion::drivers::cia402 {

DriveState decode_state(std::uint16_t sw) noexcept {
  switch (sw & 0x4F) {
    case 0x00: return DriveState::kNotReadyToSwitchOn;
    case 0x40: return DriveState::kSwitchOnDisabled;
    case 0x0F: return DriveState::kFaultReactionActive;
    case 0x08: return DriveState::kFault;
    default: break;
  }
  switch (sw & 0x6F) {
    case 0x21: return DriveState::kReadyToSwitchOn;
    case 0x23: return DriveState::kSwitchedOn;
    case 0x27: return DriveState::kOperationEnabled;
    case 0x07: return DriveState::kQuickStopActive;
    default: break;
  }
  // Bit patterns CiA 402 leaves undefined are treated as the least capable state.
  return DriveState::kNotReadyToSwitchOn;
}

std::uint16_t encode_state(DriveState state) noexcept {
  switch (state) {
    case DriveState::kNotReadyToSwitchOn: return 0x0000;
    case DriveState::kSwitchOnDisabled: return 0x0040;
    case DriveState::kReadyToSwitchOn: return 0x0021;
    case DriveState::kSwitchedOn: return 0x0023;
    case DriveState::kOperationEnabled: return 0x0027;
    case DriveState::kQuickStopActive: return 0x0007;
    case DriveState::kFaultReactionActive: return 0x000F;
    case DriveState::kFault: return 0x0008;
  }
  return 0x0000;
}

const char* state_name(DriveState state) noexcept {
  switch (state) {
    case DriveState::kNotReadyToSwitchOn: return "not_ready_to_switch_on";
    case DriveState::kSwitchOnDisabled: return "switch_on_disabled";
    case DriveState::kReadyToSwitchOn: return "ready_to_switch_on";
    case DriveState::kSwitchedOn: return "switched_on";
    case DriveState::kOperationEnabled: return "operation_enabled";
    case DriveState::kQuickStopActive: return "quick_stop_active";
    case DriveState::kFaultReactionActive: return "fault_reaction_active";
    case DriveState::kFault: return "fault";
  }
  return "unknown";
}

std::uint16_t next_controlword(DriveState state, Goal goal) noexcept {
  using namespace controlword;
  switch (goal) {
    case Goal::kDisabled:
      return kDisableVoltage;
    case Goal::kQuickStop:
      // Quick stop from Operation Enabled; elsewhere the drive is already not producing torque.
      return state == DriveState::kOperationEnabled || state == DriveState::kQuickStopActive
                 ? kQuickStop
                 : kDisableVoltage;
    case Goal::kEnabled:
      switch (state) {
        case DriveState::kSwitchOnDisabled: return kShutdown;
        case DriveState::kReadyToSwitchOn: return kSwitchOn;
        case DriveState::kSwitchedOn: return kEnableOperation;
        case DriveState::kOperationEnabled: return kEnableOperation;
        case DriveState::kQuickStopActive: return kDisableVoltage;
        case DriveState::kNotReadyToSwitchOn:
        case DriveState::kFaultReactionActive:
        case DriveState::kFault: return kDisableVoltage;
      }
  }
  return kDisableVoltage;
}

}  // namespace motion::drivers::cia402
