#pragma once

#include <cstdint>

#include "rt/time.hpp"

namespace motion::daemon {

/// Decides when the supervisor may feed the systemd watchdog: every half of WATCHDOG_USEC,
/// and only if the RT loop's cycle counter moved since the last ping. A stalled loop therefore
/// starves the watchdog and systemd restarts motiond, even though the supervisor itself is
/// alive. Plain logic, no I/O, so its rule is tested on its own.
class WatchdogFeeder {
 public:
  /// `timeout_ns` = WATCHDOG_USEC; 0 disables feeding.
  explicit WatchdogFeeder(rt::Nanos timeout_ns) noexcept : interval_ns_(timeout_ns / 2) {}

  /// True when a ping is due at `now` and the loop has advanced to `cycle_counter` since the
  /// last one. When the counter has not moved, the next call retries (a short hiccup still
  /// gets its ping as soon as the loop moves again, inside the same half period).
  bool should_ping(rt::Nanos now, std::uint64_t cycle_counter) noexcept {
    if (interval_ns_ <= 0 || now < next_ns_) return false;
    if (pinged_once_ && cycle_counter == last_counter_) {
      ++starved_checks_;
      return false;
    }
    pinged_once_ = true;
    last_counter_ = cycle_counter;
    next_ns_ = now + interval_ns_;
    return true;
  }

  rt::Nanos interval_ns() const noexcept { return interval_ns_; }
  /// Checks that found the loop stalled (for the log).
  std::uint64_t starved_checks() const noexcept { return starved_checks_; }

 private:
  rt::Nanos interval_ns_;
  rt::Nanos next_ns_ = 0;
  std::uint64_t last_counter_ = 0;
  bool pinged_once_ = false;
  std::uint64_t starved_checks_ = 0;
};

}  // namespace motion::daemon
