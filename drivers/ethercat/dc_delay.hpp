#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rt/time.hpp"

namespace motion::drivers::ethercat {

/// What one slave latched when a write to 0x0900 passed it (ETG.1000.4 distributed clocks):
/// the local time at which the frame's first bit passed each port (0x0900–0x090C, 32 bit) and
/// the local time at the processing unit (0x0918, 64 bit).
struct DcLatch {
  std::array<std::uint32_t, 4> port_ns{};
  std::uint64_t processing_unit_ns = 0;
};

/// Propagation delays of a line of slaves (frames enter on port 0, leave on port 1 to the next
/// slave; the last one closes the loop). The frame passes slave i outbound at port 0 and comes
/// back through its port 1 after the loop behind it: L_i = port1_i − port0_i (0 for the last).
/// The hop from i to i+1 and back takes L_i − L_{i+1}, so one way d_{i+1} = d_i + (L_i − L_{i+1})/2,
/// d_0 = 0 (the reference clock). 32-bit port times wrap; differences are taken modulo 2³². Pure.
std::vector<rt::Nanos> line_propagation_delays(const std::vector<DcLatch>& latches);

/// System time offsets (0x0920) that make every slave's system time equal `master_ns` at the
/// moment the latch frame passed the reference clock: slave i latched d_i later, so
/// offset_i = master_ns + d_i − local_i. Two's-complement 64-bit, as the ESC adds it. Pure.
std::vector<std::uint64_t> system_time_offsets(const std::vector<DcLatch>& latches, const std::vector<rt::Nanos>& delays,
                                               rt::Nanos master_ns);

/// The signed value of a system time difference register (0x092C: magnitude in bits 0–30, bit 31
/// set when the local copy is smaller than the received time). RT-safe.
constexpr std::int64_t decode_system_time_difference(std::uint32_t reg) noexcept {
  const auto mag = static_cast<std::int64_t>(reg & 0x7FFFFFFFu);
  return (reg & 0x80000000u) != 0 ? -mag : mag;
}
constexpr std::uint32_t encode_system_time_difference(std::int64_t local_minus_received) noexcept {
  const std::int64_t mag = local_minus_received < 0 ? -local_minus_received : local_minus_received;
  const auto m = static_cast<std::uint32_t>(mag > 0x7FFFFFFF ? 0x7FFFFFFF : mag);
  return local_minus_received < 0 ? (m | 0x80000000u) : m;
}

}  // namespace motion::drivers::ethercat
