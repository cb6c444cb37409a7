#include "daemon/overrun_tally.hpp"

#include <algorithm>
#include <cmath>

#include <spdlog/fmt/fmt.h>

namespace motion::daemon {

void OverrunTally::add(const rt::Event& e) noexcept {
  if (count_ == 0) first_cycle_ = e.cycle;
  ++count_;
  last_cycle_ = e.cycle;
  longest_streak_ = std::max(longest_streak_, static_cast<std::uint64_t>(std::llround(e.value)));
  limit_ = e.limit;
  worst_late_ns_ = std::max(worst_late_ns_, rt::overrun_lateness(e));
}

std::string OverrunTally::take_line() {
  const std::string limit = limit_ > 0.0 ? fmt::format("limit {:.0f}", limit_) : std::string("no limit");
  std::string line = fmt::format("{} overrun(s) in cycles {}..{}: longest streak {} ({}), worst {:.1f} us late", count_,
                                 first_cycle_, last_cycle_, longest_streak_, limit,
                                 static_cast<double>(worst_late_ns_) / 1e3);
  *this = OverrunTally{};
  return line;
}

}  // namespace motion::daemon
