#pragma once

#include <cstdint>

#include "drivers/canopen/nmt.hpp"
#include "rt/time.hpp"

namespace motion::drivers::canopen {

/// A 1016h sub-entry: bits 16–23 node id, bits 0–15 consumer time in ms (0 = unused).
constexpr std::uint32_t encode_consumer_entry(std::uint8_t node, std::uint16_t time_ms) noexcept {
  return (static_cast<std::uint32_t>(node) << 16) | time_ms;
}
constexpr std::uint8_t consumer_entry_node(std::uint32_t entry) noexcept {
  return static_cast<std::uint8_t>((entry >> 16) & 0xFF);
}
constexpr std::uint16_t consumer_entry_time_ms(std::uint32_t entry) noexcept {
  return static_cast<std::uint16_t>(entry & 0xFFFF);
}

/// Heartbeat consumer for one remote node, with 1016h semantics: monitoring starts with the first
/// heartbeat received (not at configuration), and the node is lost when no heartbeat arrives
/// within the consumer time. A loss is reported once and stays latched until reset(). RT-safe.
class HeartbeatConsumer {
 public:
  HeartbeatConsumer() = default;
  HeartbeatConsumer(std::uint8_t node, rt::Nanos consumer_time_ns) noexcept
      : node_(node), time_ns_(consumer_time_ns) {}

  /// A heartbeat of this node arrived at `t`.
  void on_heartbeat(NmtState state, rt::Nanos t) noexcept;
  /// Returns true exactly once, in the first check after the consumer time elapsed.
  bool check(rt::Nanos now) noexcept;
  void reset() noexcept;

  std::uint8_t node() const noexcept { return node_; }
  bool armed() const noexcept { return armed_; }
  bool lost() const noexcept { return lost_; }
  NmtState state() const noexcept { return state_; }
  rt::Nanos last_seen() const noexcept { return last_; }
  rt::Nanos consumer_time() const noexcept { return time_ns_; }

 private:
  std::uint8_t node_ = 0;
  rt::Nanos time_ns_ = 0;
  rt::Nanos last_ = 0;
  NmtState state_ = NmtState::kBootUp;
  bool armed_ = false;
  bool lost_ = false;
};

/// Heartbeat producer (1017h): due every period from the first call. RT-safe.
class HeartbeatProducer {
 public:
  explicit HeartbeatProducer(rt::Nanos period_ns = 0) noexcept : period_(period_ns) {}
  /// True when a heartbeat must go out at `now`; schedules the next one.
  bool due(rt::Nanos now) noexcept;
  rt::Nanos period() const noexcept { return period_; }

 private:
  rt::Nanos period_;
  rt::Nanos next_ = 0;
  bool started_ = false;
};

}  // namespace motion::drivers::canopen
