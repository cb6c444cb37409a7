#include "drivers/ethercat/al_state.hpp"

namespace motion::drivers::ethercat {

const char* al_state_name(AlState s) noexcept {
  switch (s) {
    case AlState::kNone: return "NONE";
    case AlState::kInit: return "INIT";
    case AlState::kPreOp: return "PRE-OP";
    case AlState::kBoot: return "BOOT";
    case AlState::kSafeOp: return "SAFE-OP";
    case AlState::kOp: return "OP";
  }
  return "?";
}

const char* al_status_code_text(std::uint16_t code) noexcept {
  switch (code) {
    case al_code::kNoError: return "no error";
    case al_code::kUnspecified: return "unspecified error";
    case al_code::kInvalidStateChange: return "invalid requested state change";
    case al_code::kUnknownState: return "unknown requested state";
    case al_code::kBootstrapNotSupported: return "bootstrap not supported";
    case al_code::kInvalidMailboxConfig: return "invalid mailbox configuration";
    case al_code::kInvalidSyncManagerConfig: return "invalid sync manager configuration";
    case al_code::kNoValidInputs: return "no valid inputs available";
    case al_code::kNoValidOutputs: return "no valid outputs";
    case al_code::kSynchronizationError: return "synchronization error";
    case al_code::kSyncManagerWatchdog: return "sync manager watchdog";
    case al_code::kInvalidSyncManagerTypes: return "invalid sync manager types";
    case al_code::kInvalidOutputConfig: return "invalid output configuration";
    case al_code::kInvalidInputConfig: return "invalid input configuration";
    case al_code::kInvalidWatchdogConfig: return "invalid watchdog configuration";
    case al_code::kNeedsColdStart: return "slave needs cold start";
    case al_code::kNeedsInit: return "slave needs INIT";
    case al_code::kNeedsPreOp: return "slave needs PRE-OP";
    case al_code::kNeedsSafeOp: return "slave needs SAFE-OP";
    case al_code::kInvalidInputMapping: return "invalid input mapping";
    case al_code::kInvalidOutputMapping: return "invalid output mapping";
    case al_code::kInconsistentSettings: return "inconsistent settings";
    case al_code::kFreeRunNotSupported: return "free run not supported";
    case al_code::kSyncNotSupported: return "synchronization not supported";
    case al_code::kFatalSyncError: return "fatal sync error";
    case al_code::kInvalidDcSyncConfig: return "invalid DC SYNC configuration";
    case al_code::kDcPllError: return "DC PLL error";
    case al_code::kDcSyncTimeout: return "DC sync timeout";
    case al_code::kDcInvalidSyncCycleTime: return "DC invalid sync cycle time";
    case al_code::kMailboxCoe: return "CoE mailbox error";
    case al_code::kEepromNoAccess: return "EEPROM no access";
    case al_code::kEepromError: return "EEPROM error";
    case al_code::kRestartedLocally: return "slave restarted locally";
    default: return "unknown AL status code";
  }
}

}  // namespace motion::drivers::ethercat
