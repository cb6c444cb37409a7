#pragma once

#include <cstdint>

namespace motion::drivers::ethercat {

/// SDO abort codes that CoE adds to those of CiA 301 (drivers/canopen/sdo_abort.hpp holds the
/// shared ones, which CoE uses unchanged).
namespace coe_abort {
inline constexpr std::uint32_t kSubIndexZeroMustBeZero = 0x06010003;  ///< sub-index 0 must be 0 for write access
inline constexpr std::uint32_t kCompleteAccessUnsupported = 0x06010004;
inline constexpr std::uint32_t kObjectExceedsMailbox = 0x06010005;    ///< object length exceeds the mailbox
inline constexpr std::uint32_t kMappedToRxPdo = 0x06010006;           ///< object mapped to an RxPDO, download blocked
inline constexpr std::uint32_t kParameterIncompatible = 0x06040043;
inline constexpr std::uint32_t kHardwareError = 0x06060000;
inline constexpr std::uint32_t kValueTooHigh = 0x06090031;
inline constexpr std::uint32_t kValueTooLow = 0x06090032;
}  // namespace coe_abort

/// The text of any SDO abort code CoE may send (CiA 301 and CoE's own). RT-safe.
const char* coe_abort_text(std::uint32_t code) noexcept;

}  // namespace motion::drivers::ethercat
