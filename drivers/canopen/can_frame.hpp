#pragma once

#include <array>
#include <cstdint>

#include "rt/time.hpp"

namespace motion::drivers::canopen {

/// One classic CAN frame (11-bit identifier, up to 8 data bytes) as it crosses the CanPort seam.
struct CanFrame {
  static constexpr std::uint8_t kRtr = 1u << 0;    ///< remote transmission request
  static constexpr std::uint8_t kError = 1u << 1;  ///< controller error frame (SocketCAN CAN_ERR_FLAG)
  static constexpr std::uint8_t kEcho = 1u << 2;   ///< our own frame, looped back after it went out

  std::uint32_t id = 0;  ///< COB-ID (11 bits), or the error class bits for an error frame
  std::uint8_t len = 0;  ///< DLC, 0–8
  std::uint8_t flags = 0;
  std::array<std::uint8_t, 8> data{};
  rt::Nanos rx_ns = 0;  ///< kernel receive stamp on CLOCK_MONOTONIC (0 when unknown)

  bool is_error() const noexcept { return (flags & kError) != 0; }
  /// A remote request: its DLC says how much it asks for, it carries no data.
  bool is_rtr() const noexcept { return (flags & kRtr) != 0; }
  bool is_echo() const noexcept { return (flags & kEcho) != 0; }
};

/// CANopen function codes of the predefined connection set (CiA 301), COB-ID = code + node id.
namespace cob {
inline constexpr std::uint32_t kNmt = 0x000;
inline constexpr std::uint32_t kSync = 0x080;
inline constexpr std::uint32_t kEmcy = 0x080;
inline constexpr std::uint32_t kTpdo1 = 0x180;  ///< TPDOn = 0x180 + 0x100·(n−1)
inline constexpr std::uint32_t kRpdo1 = 0x200;  ///< RPDOn = 0x200 + 0x100·(n−1)
inline constexpr std::uint32_t kSdoTx = 0x580;  ///< server → client
inline constexpr std::uint32_t kSdoRx = 0x600;  ///< client → server
inline constexpr std::uint32_t kHeartbeat = 0x700;

constexpr std::uint32_t tpdo(int n, std::uint8_t node) noexcept {
  return kTpdo1 + 0x100u * static_cast<std::uint32_t>(n) + node;
}
constexpr std::uint32_t rpdo(int n, std::uint8_t node) noexcept {
  return kRpdo1 + 0x100u * static_cast<std::uint32_t>(n) + node;
}
constexpr std::uint8_t node_of(std::uint32_t id) noexcept { return static_cast<std::uint8_t>(id & 0x7F); }
constexpr std::uint32_t function_of(std::uint32_t id) noexcept { return id & 0x780; }
}  // namespace cob

/// Little-endian access to frame payloads. RT-safe.
inline std::uint32_t read_le(const std::uint8_t* p, int bytes) noexcept {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
inline void write_le(std::uint8_t* p, std::uint32_t v, int bytes) noexcept {
  for (int i = 0; i < bytes; ++i) {
    p[i] = static_cast<std::uint8_t>(v & 0xFF);
    v >>= 8;
  }
}

}  // namespace motion::drivers::canopen
