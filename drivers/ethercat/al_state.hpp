#pragma once

#include <cstdint>

namespace motion::drivers::ethercat {

/// The EtherCAT state machine (ESM) states as coded in AL control / AL status bits 0–3.
enum class AlState : std::uint8_t {
  kNone = 0,
  kInit = 1,
  kPreOp = 2,
  kBoot = 3,
  kSafeOp = 4,
  kOp = 8,
};
/// AL status bit 4: the slave refused or left a state; AL status code says why.
inline constexpr std::uint16_t kAlErrorFlag = 0x10;
/// AL control bit 4: acknowledge the error indication.
inline constexpr std::uint16_t kAlAcknowledge = 0x10;

/// The state part of an AL status value. RT-safe.
constexpr AlState al_state_of(std::uint16_t al_status) noexcept { return static_cast<AlState>(al_status & 0x0F); }
/// "INIT", "PRE-OP", "BOOT", "SAFE-OP", "OP", or "NONE"/"?" . RT-safe.
const char* al_state_name(AlState s) noexcept;

/// AL status codes (0x0134) of ETG.1000.6 that this stack names. One doc line per value.
namespace al_code {
inline constexpr std::uint16_t kNoError = 0x0000;
inline constexpr std::uint16_t kUnspecified = 0x0001;              ///< unspecified error
inline constexpr std::uint16_t kInvalidStateChange = 0x0011;       ///< requested state change not allowed
inline constexpr std::uint16_t kUnknownState = 0x0012;             ///< requested state unknown
inline constexpr std::uint16_t kBootstrapNotSupported = 0x0013;
inline constexpr std::uint16_t kInvalidMailboxConfig = 0x0016;     ///< SM0/SM1 do not match the SII
inline constexpr std::uint16_t kInvalidSyncManagerConfig = 0x0017;
inline constexpr std::uint16_t kNoValidInputs = 0x0018;
inline constexpr std::uint16_t kNoValidOutputs = 0x0019;
inline constexpr std::uint16_t kSynchronizationError = 0x001A;
inline constexpr std::uint16_t kSyncManagerWatchdog = 0x001B;      ///< no process data for the watchdog time
inline constexpr std::uint16_t kInvalidSyncManagerTypes = 0x001C;
inline constexpr std::uint16_t kInvalidOutputConfig = 0x001D;      ///< SM2 length/address does not match the mapping
inline constexpr std::uint16_t kInvalidInputConfig = 0x001E;       ///< SM3 length/address does not match the mapping
inline constexpr std::uint16_t kInvalidWatchdogConfig = 0x001F;
inline constexpr std::uint16_t kNeedsColdStart = 0x0020;
inline constexpr std::uint16_t kNeedsInit = 0x0021;
inline constexpr std::uint16_t kNeedsPreOp = 0x0022;
inline constexpr std::uint16_t kNeedsSafeOp = 0x0023;
inline constexpr std::uint16_t kInvalidInputMapping = 0x0024;
inline constexpr std::uint16_t kInvalidOutputMapping = 0x0025;
inline constexpr std::uint16_t kInconsistentSettings = 0x0026;
inline constexpr std::uint16_t kFreeRunNotSupported = 0x0027;
inline constexpr std::uint16_t kSyncNotSupported = 0x0028;
inline constexpr std::uint16_t kFatalSyncError = 0x002C;
inline constexpr std::uint16_t kInvalidDcSyncConfig = 0x0030;      ///< SYNC0 not active or cycle time not accepted
inline constexpr std::uint16_t kDcPllError = 0x0032;
inline constexpr std::uint16_t kDcSyncTimeout = 0x0034;
inline constexpr std::uint16_t kDcInvalidSyncCycleTime = 0x0035;
inline constexpr std::uint16_t kMailboxCoe = 0x0043;               ///< CoE mailbox error
inline constexpr std::uint16_t kEepromNoAccess = 0x0050;
inline constexpr std::uint16_t kEepromError = 0x0051;
inline constexpr std::uint16_t kRestartedLocally = 0x0060;
}  // namespace al_code

/// The text of an AL status code ("unknown AL status code" otherwise). RT-safe (static strings).
const char* al_status_code_text(std::uint16_t code) noexcept;

}  // namespace motion::drivers::ethercat
