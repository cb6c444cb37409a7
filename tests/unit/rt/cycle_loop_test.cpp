// The loop on simulated time: the distributed-clock grid, overrun detection and the K-in-a-row
// policy, clean shutdown. Time is injected through SimClock, so the checks are exact.
#include <gtest/gtest.h>

#include <time.h>

#include <cstdlib>

#include <thread>
#include <vector>

#include "rt/cycle_loop.hpp"

namespace motion::rt {
namespace {

class RecordingTask final : public CycleTask {
 public:
  explicit RecordingTask(SimClock& clock) : clock_(clock) {}
  bool run_cycle(const CycleTiming& t, PhaseTimes&) noexcept override {
    timings.push_back(t);
    if (delay_at_ && t.cycle >= first_delay_ && t.cycle < first_delay_ + delays_) clock_.advance(delay_);
    if (t.overrun_limit_reached) ++limit_reports;
    if (t.shutdown_requested) return ++shutdown_cycles < 5;  // ramps down over 5 cycles
    return t.cycle + 1 < max_cycles;
  }
  void delay(std::uint64_t first, std::uint64_t count, Nanos by) {
    delay_at_ = true;
    first_delay_ = first;
    delays_ = count;
    delay_ = by;
  }
  std::vector<CycleTiming> timings;
  std::uint64_t max_cycles = 1000;
  int limit_reports = 0;
  int shutdown_cycles = 0;

 private:
  SimClock& clock_;
  bool delay_at_ = false;
  std::uint64_t first_delay_ = 0, delays_ = 0;
  Nanos delay_ = 0;
};

// A task that leaves its last phase open: the loop closes it at the end of the work, so the
// phase spans from where the task said it began to the loop's own end-of-work reading.
class OpenPhaseTask final : public CycleTask {
 public:
  bool run_cycle(const CycleTiming& t, PhaseTimes& phases) noexcept override {
    phases.ns[0] = 1000;  // a closed phase keeps what the task wrote
    phases.open_phase = 2;
    phases.open_since = monotonic_now();
    const Nanos until = phases.open_since + 200'000;
    while (monotonic_now() < until) {
    }
    return t.cycle + 1 < 20;
  }
};

TEST(CycleLoop, AnOpenPhaseIsClosedAtTheEndOfTheWork) {
  SimClock clock;
  OpenPhaseTask task;
  LoopConfig cfg;
  cfg.period_ns = rt::kNanosPerMilli;
  CycleLoop loop(clock, cfg, task);
  loop.run();
  const CycleStats& st = loop.stats();
  EXPECT_EQ(st.phase[0].max(), 1000);
  EXPECT_GE(st.phase[2].percentile(0.0), 200'000);            // at least the open span ...
  EXPECT_LE(st.phase[2].max(), st.compute.max());              // ... and within the work
  EXPECT_EQ(st.phase[1].max(), 0);
}

TEST(CycleLoop, NominalTimesLieOnTheGrid) {
  SimClock clock(123'456);
  RecordingTask task(clock);
  task.timings.reserve(2000);
  LoopConfig cfg;
  cfg.period_ns = 125'000;  // 8 kHz
  cfg.shift_ns = 20'000;
  CycleLoop loop(clock, cfg, task);
  loop.run();
  ASSERT_EQ(task.timings.size(), 1000u);
  const Nanos t0 = task.timings.front().t_k;
  EXPECT_EQ(t0 % cfg.period_ns, 0);
  EXPECT_GT(t0, 123'456);
  for (std::size_t k = 0; k < task.timings.size(); ++k) {
    const auto& t = task.timings[k];
    EXPECT_EQ(t.cycle, k);
    EXPECT_EQ(t.t_k, t0 + static_cast<Nanos>(k) * cfg.period_ns);
    EXPECT_EQ(t.planned_wake, t.t_k - cfg.shift_ns);
    EXPECT_EQ(t.actual_wake, t.planned_wake);  // simulated time wakes exactly
  }
  EXPECT_EQ(loop.stats().overruns, 0u);
  EXPECT_EQ(loop.stats().cycles, 1000u);
  EXPECT_TRUE(loop.finished());
}

TEST(CycleLoop, OneLateCycleIsOneOverrunAndTheGridHolds) {
  SimClock clock;
  RecordingTask task(clock);
  task.timings.reserve(2000);
  task.delay(100, 1, 250'000);  // cycle 100 takes 2.5 periods
  LoopConfig cfg;
  cfg.period_ns = 100'000;
  CycleLoop loop(clock, cfg, task);
  loop.run();
  EXPECT_EQ(loop.stats().overruns, 1u);
  // It ended 1.5 periods after the next wake: cycle 101's slot is gone and skipped, cycle 102
  // starts half a period late.
  EXPECT_EQ(loop.stats().skipped_cycles, 1u);
  // After the overrun the loop is back on the grid: t_k still = t0 + k·T for the cycles that ran.
  const Nanos t0 = task.timings.front().t_k;
  for (const auto& t : task.timings) EXPECT_EQ((t.t_k - t0) % cfg.period_ns, 0);
  EXPECT_EQ(task.timings[101].cycle, 102u);
  EXPECT_EQ(task.timings[101].actual_wake - task.timings[101].planned_wake, 50'000);
  EXPECT_EQ(task.timings[101].consecutive_overruns, 1u);
  EXPECT_EQ(task.timings[102].consecutive_overruns, 0u);
  EXPECT_EQ(task.limit_reports, 0);
}

TEST(CycleLoop, KOverrunsInARowRaiseTheLimitOnce) {
  SimClock clock;
  RecordingTask task(clock);
  task.timings.reserve(2000);
  task.delay(200, 7, 100'500);  // 7 cycles each a bit longer than a period
  LoopConfig cfg;
  cfg.period_ns = 100'000;
  cfg.overrun_limit = 5;
  CycleLoop loop(clock, cfg, task);
  loop.run();
  EXPECT_EQ(loop.stats().overruns, 7u);
  EXPECT_EQ(loop.stats().max_consecutive_overruns, 7u);
  EXPECT_EQ(task.limit_reports, 1);
  // The flag arrives on the cycle after the K-th overrun.
  for (const auto& t : task.timings) {
    if (t.overrun_limit_reached) {
      EXPECT_EQ(t.consecutive_overruns, 5u);
    }
  }
}

TEST(CycleLoop, FourOverrunsInARowAreBelowALimitOfFive) {
  SimClock clock;
  RecordingTask task(clock);
  task.timings.reserve(2000);
  task.delay(10, 4, 100'500);
  LoopConfig cfg;
  cfg.period_ns = 100'000;
  cfg.overrun_limit = 5;
  CycleLoop loop(clock, cfg, task);
  loop.run();
  EXPECT_EQ(loop.stats().overruns, 4u);
  EXPECT_EQ(task.limit_reports, 0);
}

TEST(CycleLoop, ShutdownAfterCyclesLetsTheTaskRampDown) {
  SimClock clock;
  RecordingTask task(clock);
  task.max_cycles = 1'000'000;
  task.timings.reserve(2000);
  LoopConfig cfg;
  cfg.period_ns = 1'000'000;
  cfg.shutdown_after_cycles = 300;
  CycleLoop loop(clock, cfg, task);
  loop.run();
  EXPECT_EQ(task.timings.size(), 305u);
  EXPECT_FALSE(task.timings[299].shutdown_requested);
  EXPECT_TRUE(task.timings[300].shutdown_requested);
}

TEST(CycleLoop, RequestShutdownFromAnotherThreadEndsTheLoop) {
  SimClock clock;
  RecordingTask task(clock);
  task.max_cycles = ~0ull;
  task.timings.reserve(1 << 16);
  LoopConfig cfg;
  cfg.period_ns = 1'000;
  CycleLoop loop(clock, cfg, task);
  std::thread t([&] { loop.run(); });
  while (loop.cycle_counter() < 1000) std::this_thread::yield();
  loop.request_shutdown();
  t.join();
  EXPECT_TRUE(loop.finished());
  EXPECT_EQ(task.shutdown_cycles, 5);
}

Nanos read_clock(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<Nanos>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

// docs/faults.md row 18, on this machine: the real clock's reading and its sleep are both on
// CLOCK_MONOTONIC. CLOCK_REALTIME is seconds since 1970, far from the monotonic reading, so a
// reading of it falls outside the bracket, and a sleep on it to a monotonic deadline returns at
// once. (Stepping CLOCK_REALTIME under a running motiond is a HIL scenario: inside its VM.)
TEST(MonotonicClock, ReadsAndSleepsOnClockMonotonicNotRealtime) {
  MonotonicClock clock;
  EXPECT_TRUE(clock.is_monotonic());
  const Nanos before = read_clock(CLOCK_MONOTONIC);
  const Nanos now = clock.now();
  const Nanos after = read_clock(CLOCK_MONOTONIC);
  ASSERT_GT(std::abs(read_clock(CLOCK_REALTIME) - after), kNanosPerSecond) << "the two clocks must differ for this check";
  EXPECT_GE(now, before);
  EXPECT_LE(now, after);
  const Nanos deadline = clock.now() + 5 * kNanosPerMilli;
  clock.sleep_until(deadline);
  const Nanos woke = read_clock(CLOCK_MONOTONIC);
  EXPECT_GE(woke, deadline) << "returned before its monotonic deadline";
  EXPECT_LT(woke, deadline + kNanosPerSecond);
}

}  // namespace
}  // namespace motion::rt
