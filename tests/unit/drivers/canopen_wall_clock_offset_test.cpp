#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "drivers/canopen/wall_clock_offset.hpp"

namespace motion::drivers::canopen {
namespace {

// A measurement of the true offset `truth` at monotonic time `m1` with a bracket of `window`:
// the wall-clock read happened anywhere inside it (`where` in [0, 1]).
struct Reading {
  rt::Nanos m1, real, m2;
};
Reading read_at(rt::Nanos truth, rt::Nanos m1, rt::Nanos window, double where) {
  const auto inside = static_cast<rt::Nanos>(where * static_cast<double>(window));
  return {m1, m1 + inside + truth, m1 + window};
}

constexpr rt::Nanos kUs = rt::kNanosPerMicro;
constexpr rt::Nanos kHour = 3600 * rt::kNanosPerSecond;

TEST(WallClockOffset, FirstMeasurementIsKeptToHalfItsBracket) {
  WallClockOffset o;
  const rt::Nanos truth = 1'700'000'000 * rt::kNanosPerSecond;
  const Reading r = read_at(truth, 1000 * kUs, 40 * kUs, 0.9);
  EXPECT_TRUE(o.offer(r.m1, r.real, r.m2));
  EXPECT_LE(std::llabs(o.offset() - truth), 20 * kUs);
  EXPECT_EQ(o.window(), 40 * kUs);
}

TEST(WallClockOffset, WithASteadyWallClockOnlyATighterBracketChangesIt) {
  // Brackets from 5 µs to 400 µs (a loaded user-mode Linux); the truth does not move, so every
  // bracket holds it, no two are disjoint, and the kept offset changes only for a tighter one.
  std::mt19937 rng(7);
  std::uniform_int_distribution<rt::Nanos> width(5 * kUs, 400 * kUs);
  std::uniform_real_distribution<double> where(0.0, 1.0);
  const rt::Nanos truth = 42 * rt::kNanosPerSecond + 123;
  WallClockOffset o;
  rt::Nanos m = 0;
  for (int i = 0; i < 10000; ++i) {
    m += 100 * rt::kNanosPerMilli;
    const Reading r = read_at(truth, m, width(rng), where(rng));
    const rt::Nanos before = o.window();
    if (o.offer(r.m1, r.real, r.m2) && before != 0) {
      EXPECT_LT(o.window(), before) << "measurement " << i;
    }
    EXPECT_LE(std::llabs(o.offset() - truth), o.window() / 2 + 1);
  }
}

TEST(WallClockOffset, AStepIsFollowedAtOnceEvenThroughAWideBracket) {
  // The kept offset came from a tight bracket; the wall clock then steps by ±1 h and the next
  // measurement happens to be slow (a VM stall). Its bracket cannot overlap the kept one, so the
  // kept offset is wrong by an hour and is replaced: frames stamped after the step stay on time.
  for (const rt::Nanos step : {kHour, -2 * kHour, kHour}) {
    WallClockOffset o;
    const rt::Nanos truth = 5 * kHour;
    const Reading tight = read_at(truth, 0, 3 * kUs, 0.5);
    ASSERT_TRUE(o.offer(tight.m1, tight.real, tight.m2));
    const Reading slow = read_at(truth + step, 100 * rt::kNanosPerMilli, 4400 * kUs, 0.2);
    EXPECT_TRUE(o.offer(slow.m1, slow.real, slow.m2));
    EXPECT_LE(std::llabs(o.offset() - (truth + step)), 2200 * kUs);
    // And the next tight bracket sharpens it again.
    const Reading again = read_at(truth + step, 200 * rt::kNanosPerMilli, 3 * kUs, 0.5);
    EXPECT_TRUE(o.offer(again.m1, again.real, again.m2));
    EXPECT_LE(std::llabs(o.offset() - (truth + step)), 2 * kUs);
  }
}

TEST(WallClockOffset, ASlewIsFollowedWithinTheBrackets) {
  // NTP slewing the wall clock by 500 ppm: the truth moves 50 µs per 100 ms. Whatever the
  // brackets, the kept offset is never further from the truth than its own half bracket plus the
  // widest new one (the latest bracket holds the truth and overlaps the kept one, or replaced it).
  std::mt19937 rng(11);
  std::uniform_int_distribution<rt::Nanos> width(5 * kUs, 300 * kUs);
  std::uniform_real_distribution<double> where(0.0, 1.0);
  WallClockOffset o;
  rt::Nanos truth = 17 * rt::kNanosPerSecond, m = 0;
  for (int i = 0; i < 20000; ++i) {
    m += 100 * rt::kNanosPerMilli;
    truth += 50 * kUs;
    const Reading r = read_at(truth, m, width(rng), where(rng));
    o.offer(r.m1, r.real, r.m2);
    EXPECT_LE(std::llabs(o.offset() - truth), o.window() / 2 + 300 * kUs) << "measurement " << i;
  }
}

}  // namespace
}  // namespace motion::drivers::canopen
