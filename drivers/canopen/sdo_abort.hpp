#pragma once

#include <cstdint>

namespace motion::drivers::canopen {

/// SDO abort codes of CiA 301 that this stack produces or understands.
namespace sdo_abort {
inline constexpr std::uint32_t kNone = 0;
inline constexpr std::uint32_t kToggleBit = 0x05030000;        ///< toggle bit not alternated
inline constexpr std::uint32_t kTimeout = 0x05040000;          ///< SDO protocol timed out
inline constexpr std::uint32_t kBadCommand = 0x05040001;       ///< command specifier not valid
inline constexpr std::uint32_t kOutOfMemory = 0x05040005;      ///< out of memory
inline constexpr std::uint32_t kUnsupportedAccess = 0x06010000;  ///< unsupported access
inline constexpr std::uint32_t kWriteOnly = 0x06010001;        ///< read of a write-only object
inline constexpr std::uint32_t kReadOnly = 0x06010002;         ///< write of a read-only object
inline constexpr std::uint32_t kNoObject = 0x06020000;         ///< object does not exist
inline constexpr std::uint32_t kNotMappable = 0x06040041;      ///< object cannot be mapped to a PDO
inline constexpr std::uint32_t kPdoTooLong = 0x06040042;       ///< mapped objects exceed the PDO length
inline constexpr std::uint32_t kLengthMismatch = 0x06070010;   ///< data type length does not match
inline constexpr std::uint32_t kLengthTooHigh = 0x06070012;    ///< data type length too high
inline constexpr std::uint32_t kLengthTooLow = 0x06070013;     ///< data type length too low
inline constexpr std::uint32_t kNoSubIndex = 0x06090011;       ///< sub-index does not exist
inline constexpr std::uint32_t kInvalidValue = 0x06090030;     ///< value range exceeded
inline constexpr std::uint32_t kGeneral = 0x08000000;          ///< general error
inline constexpr std::uint32_t kCannotStore = 0x08000020;      ///< cannot be transferred or stored
inline constexpr std::uint32_t kDeviceState = 0x08000022;      ///< not in the present device state
}  // namespace sdo_abort

/// Text of an abort code for error messages ("unknown abort code" for others).
const char* sdo_abort_text(std::uint32_t code) noexcept;

}  // namespace motion::drivers::canopen
