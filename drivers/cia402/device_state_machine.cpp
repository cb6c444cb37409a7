#include "drivers/cia402/device_state_machine.hpp"

namespace motion::drivers::cia402 {
namespace {

// Device-control command decoding of CiA 402, table "command coding" (bits 7, 3, 2, 1, 0).
bool is_disable_voltage(std::uint16_t cw) noexcept { return (cw & 0x0002) == 0; }
bool is_quick_stop(std::uint16_t cw) noexcept { return (cw & 0x0006) == 0x0002; }
bool is_shutdown(std::uint16_t cw) noexcept { return (cw & 0x0007) == 0x0006; }
bool is_switch_on(std::uint16_t cw) noexcept { return (cw & 0x000F) == 0x0007; }
bool is_enable_operation(std::uint16_t cw) noexcept { return (cw & 0x000F) == 0x000F; }

}  // namespace

DriveState DeviceStateMachine::on_controlword(std::uint16_t cw) noexcept {
  const bool reset_edge = (cw & 0x0080) != 0 && (last_controlword_ & 0x0080) == 0;
  last_controlword_ = cw;
  if ((cw & 0x0080) != 0 && state_ != DriveState::kFault) {
    return state_;  // bit 7 set masks the other commands until it falls
  }
  switch (state_) {
    case DriveState::kNotReadyToSwitchOn:
    case DriveState::kFaultReactionActive:
      break;  // leave only by internal events
    case DriveState::kFault:
      if (reset_edge) state_ = DriveState::kSwitchOnDisabled;  // 15
      break;
    case DriveState::kSwitchOnDisabled:
      if (is_shutdown(cw)) state_ = DriveState::kReadyToSwitchOn;  // 2
      break;
    case DriveState::kReadyToSwitchOn:
      if (is_disable_voltage(cw) || is_quick_stop(cw)) state_ = DriveState::kSwitchOnDisabled;  // 7
      else if (is_switch_on(cw)) state_ = DriveState::kSwitchedOn;  // 3
      else if (is_enable_operation(cw)) state_ = DriveState::kOperationEnabled;  // 3 + 4
      break;
    case DriveState::kSwitchedOn:
      if (is_disable_voltage(cw) || is_quick_stop(cw)) state_ = DriveState::kSwitchOnDisabled;  // 10
      else if (is_shutdown(cw)) state_ = DriveState::kReadyToSwitchOn;  // 6
      else if (is_enable_operation(cw)) state_ = DriveState::kOperationEnabled;  // 4
      break;
    case DriveState::kOperationEnabled:
      if (is_disable_voltage(cw)) state_ = DriveState::kSwitchOnDisabled;  // 9
      else if (is_quick_stop(cw)) state_ = DriveState::kQuickStopActive;  // 11
      else if (is_shutdown(cw)) state_ = DriveState::kReadyToSwitchOn;  // 8
      else if (is_switch_on(cw)) state_ = DriveState::kSwitchedOn;  // 5
      break;
    case DriveState::kQuickStopActive:
      if (is_disable_voltage(cw)) state_ = DriveState::kSwitchOnDisabled;  // 12
      break;
  }
  return state_;
}

void DeviceStateMachine::power_up_done() noexcept {
  if (state_ == DriveState::kNotReadyToSwitchOn) state_ = DriveState::kSwitchOnDisabled;
}

void DeviceStateMachine::raise_fault() noexcept {
  if (state_ != DriveState::kFault) state_ = DriveState::kFaultReactionActive;
}

void DeviceStateMachine::fault_reaction_done() noexcept {
  if (state_ == DriveState::kFaultReactionActive) state_ = DriveState::kFault;
}

void DeviceStateMachine::quick_stop_done() noexcept {
  if (state_ == DriveState::kQuickStopActive) state_ = DriveState::kSwitchOnDisabled;
}

std::uint16_t DeviceStateMachine::statusword(std::uint16_t extra) const noexcept {
  // The state bits (0–3, 5, 6) come from the state alone: a caller's extra bits cannot forge one.
  constexpr std::uint16_t kStateBits = 0x006F;
  std::uint16_t sw = static_cast<std::uint16_t>(encode_state(state_) | statusword::kRemote |
                                                (extra & ~kStateBits));
  if (power_stage_on() || state_ == DriveState::kSwitchedOn) sw |= statusword::kVoltageEnabled;
  return sw;
}

bool DeviceStateMachine::power_stage_on() const noexcept {
  return state_ == DriveState::kOperationEnabled || state_ == DriveState::kQuickStopActive ||
         state_ == DriveState::kFaultReactionActive;
}

}  // namespace motion::drivers::cia402
