#pragma once

#include <cstdint>

namespace motion::drivers::cia402 {

/// The CiA 402 power state machine states, as decoded from the statusword (6041h).
enum class DriveState : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
};

/// Controlword (6040h) commands, the device-control bits 0–3 and 7.
namespace controlword {
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;
inline constexpr std::uint16_t kDisableOperation = 0x0007;
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kFaultReset = 0x0080;  ///< acts on the rising edge only
}  // namespace controlword

/// Statusword bits beyond the state.
namespace statusword {
inline constexpr std::uint16_t kVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kWarning = 1u << 7;
inline constexpr std::uint16_t kRemote = 1u << 9;
inline constexpr std::uint16_t kTargetReached = 1u << 10;
inline constexpr std::uint16_t kInternalLimit = 1u << 11;
}  // namespace statusword

/// Decodes the state with the masks of CiA 402 (0x4F / 0x6F). RT-safe.
DriveState decode_state(std::uint16_t statusword) noexcept;

/// The statusword state bits for a state (bits 0–3, 5, 6). RT-safe.
std::uint16_t encode_state(DriveState state) noexcept;

/// The state's name as in CiA 402, for logs.
const char* state_name(DriveState state) noexcept;

/// What the master wants an axis to be.
enum class Goal : std::uint8_t { kDisabled, kEnabled, kQuickStop };

/// Master side: the controlword that moves a drive in `state` one step towards `goal`.
/// Fault reset is *not* issued here: it is an explicit operator command (no automatic
/// re-enable after a fault). RT-safe.
std::uint16_t next_controlword(DriveState state, Goal goal) noexcept;

}  // namespace motion::drivers::cia402
