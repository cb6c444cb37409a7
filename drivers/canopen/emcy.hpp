#pragma once

#include <array>
#include <cstdint>

#include "drivers/canopen/can_frame.hpp"

namespace motion::drivers::canopen {

/// An emergency message (CiA 301 EMCY, COB-ID 0x80 + node).
struct Emergency {
  std::uint8_t node = 0;
  std::uint16_t error_code = 0;     ///< 0x0000 = error reset / no error
  std::uint8_t error_register = 0;  ///< 1001h
  std::array<std::uint8_t, 5> manufacturer{};
  std::array<std::uint8_t, 8> raw{};
};

/// Error codes this project raises or acts on.
namespace emcy_code {
inline constexpr std::uint16_t kNoError = 0x0000;
inline constexpr std::uint16_t kGeneric = 0x1000;
inline constexpr std::uint16_t kMotorOverTemperature = 0x4310;
inline constexpr std::uint16_t kHeartbeatError = 0x8130;  ///< life guard / heartbeat consumer timeout
inline constexpr std::uint16_t kFollowingError = 0x8611;
}  // namespace emcy_code

/// Decodes an EMCY; false unless the id is 0x81–0xFF and the length exactly 8. RT-safe.
bool decode_emcy(const CanFrame& frame, Emergency& out) noexcept;
/// Builds one. RT-safe.
CanFrame make_emcy(std::uint8_t node, std::uint16_t code, std::uint8_t error_register) noexcept;

}  // namespace motion::drivers::canopen
