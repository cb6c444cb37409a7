#pragma once

#include <cstdint>
#include <string>

#include "rt/event.hpp"

namespace motion::daemon {

/// Overrun warnings folded into one log line per interval. A loop that overruns every cycle at
/// 20 kHz raises thousands of them a second; each one still reaches the event consumers (DDS,
/// the event log) as it is, only its log line is summed up here: how many, over which cycles,
/// the longest streak (overruns in a row, against the configured limit) and the worst lateness.
/// Non-RT: the supervisor's thread only.
class OverrunTally {
 public:
  /// Counts one kOverrun event.
  void add(const rt::Event& overrun) noexcept;
  bool empty() const noexcept { return count_ == 0; }
  std::uint64_t count() const noexcept { return count_; }
  std::uint64_t longest_streak() const noexcept { return longest_streak_; }
  rt::Nanos worst_late_ns() const noexcept { return worst_late_ns_; }
  /// The summary of what was counted since the last call, then starts over.
  std::string take_line();

 private:
  std::uint64_t count_ = 0;
  std::uint64_t first_cycle_ = 0;
  std::uint64_t last_cycle_ = 0;
  std::uint64_t longest_streak_ = 0;
  double limit_ = 0.0;
  rt::Nanos worst_late_ns_ = 0;
};

}  // namespace motion::daemon
