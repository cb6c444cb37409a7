// The watchdog rule: a ping at most every half WATCHDOG_USEC, and only when the RT cycle
// counter moved since the last one.
#include <gtest/gtest.h>

#include "daemon/service/watchdog.hpp"

namespace motion::daemon {
namespace {

constexpr rt::Nanos kMs = rt::kNanosPerMilli;

TEST(WatchdogFeeder, PingsEveryHalfTimeoutWhileTheCounterAdvances) {
  WatchdogFeeder f(200 * kMs);
  EXPECT_EQ(f.interval_ns(), 100 * kMs);
  int pings = 0;
  std::uint64_t counter = 0;
  for (rt::Nanos t = 0; t <= 1000 * kMs; t += 10 * kMs) {  // a 10 ms supervisor tick
    counter += 10;
    pings += f.should_ping(t, counter);
  }
  EXPECT_EQ(pings, 11);  // t = 0, 100, ..., 1000 ms
}

TEST(WatchdogFeeder, AStalledCounterStarvesTheWatchdog) {
  WatchdogFeeder f(200 * kMs);
  EXPECT_TRUE(f.should_ping(0, 5));
  int pings = 0;
  for (rt::Nanos t = 10 * kMs; t <= 2000 * kMs; t += 10 * kMs) pings += f.should_ping(t, 5);
  EXPECT_EQ(pings, 0);
  EXPECT_GT(f.starved_checks(), 0u);
}

TEST(WatchdogFeeder, AShortHiccupGetsItsPingAsSoonAsTheLoopMovesAgain) {
  WatchdogFeeder f(200 * kMs);
  EXPECT_TRUE(f.should_ping(0, 1));
  EXPECT_FALSE(f.should_ping(100 * kMs, 1));   // due, but no progress
  EXPECT_FALSE(f.should_ping(120 * kMs, 1));
  EXPECT_TRUE(f.should_ping(130 * kMs, 2));    // progress: ping at once, within the timeout
  EXPECT_FALSE(f.should_ping(200 * kMs, 3));   // next one due 100 ms after that ping
  EXPECT_TRUE(f.should_ping(230 * kMs, 3));
}

TEST(WatchdogFeeder, NoTimeoutNoPings) {
  WatchdogFeeder f(0);
  for (rt::Nanos t = 0; t < 1000 * kMs; t += kMs) EXPECT_FALSE(f.should_ping(t, static_cast<std::uint64_t>(t)));
}

}  // namespace
}  // namespace motion::daemon
