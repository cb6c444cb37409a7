#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>
#include <algorithm>

#include "drivers/canopen/clock_sync.hpp"

namespace motion::drivers::canopen {
namespace {

// A node clock that runs `ppm` fast with an offset, sampled at SYNC with receive jitter,
// truncated to µs as 1013h carries it.
struct DriftingNode {
  double ppm;
  double offset_ns;
  std::uint32_t stamp(rt::Nanos master_ns, double jitter_ns) const {
    const double node_ns = offset_ns + static_cast<double>(master_ns) * (1.0 + ppm * 1e-6) + jitter_ns;
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(node_ns / 1000.0));
  }
};

TEST(ClockSync, FiftyPpmIsTrackedToWellUnderTwentyMicroseconds) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> jitter(-5000.0, 5000.0);  // ±5 µs
  const DriftingNode node{50.0, 3.7e9, };
  ClockSyncEstimator e;
  const rt::Nanos t0 = 123 * rt::kNanosPerSecond;
  double worst_late = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const rt::Nanos t = t0 + k * rt::kNanosPerMilli;
    e.add(t, node.stamp(t, jitter(rng)));
    if (k > 300) worst_late = std::max(worst_late, e.sync_error_ns());
  }
  EXPECT_NEAR(e.drift_ppm(), 50.0, 5.0);
  EXPECT_LT(worst_late, 20'000.0);
  // The mapping back to master time is within the jitter plus the µs truncation.
  const rt::Nanos t = t0 + 2000 * rt::kNanosPerMilli;
  EXPECT_LT(std::abs(static_cast<double>(e.to_master(node.stamp(t, 0.0)) - t)), 7000.0);
}

TEST(ClockSync, NegativeDriftAndTheThirtyTwoBitWrap) {
  // Start 2 s before the µs counter wraps: the estimate must not jump.
  const double wrap_ns = 4294967296.0 * 1000.0;
  const DriftingNode node{-80.0, wrap_ns - 2e9, };
  ClockSyncEstimator e;
  for (int k = 0; k < 4000; ++k) {
    const rt::Nanos t = k * rt::kNanosPerMilli;
    e.add(t, node.stamp(t, 0.0));
  }
  EXPECT_NEAR(e.drift_ppm(), -80.0, 1.0);
  EXPECT_LT(e.sync_error_ns(), 2000.0);
}

TEST(ClockSync, AStepInTheNodeClockShowsAsSyncError) {
  const DriftingNode node{0.0, 0.0};
  ClockSyncEstimator e;
  for (int k = 0; k < 100; ++k) e.add(k * rt::kNanosPerMilli, node.stamp(k * rt::kNanosPerMilli, 0.0));
  EXPECT_LT(e.sync_error_ns(), 1500.0);
  const rt::Nanos t = 100 * rt::kNanosPerMilli;
  e.add(t, node.stamp(t, 0.0) + 500);  // 500 µs jump
  EXPECT_NEAR(e.sync_error_ns(), 500'000.0, 1500.0);
}

// SYNC k at k ms; the node answers SYNC k in cycle k or, when late, beside SYNC k+1. The stamps
// are paired with the SYNC they were taken at, whichever SYNC is newest when they arrive.
TEST(ClockSync, LateAnswersArePairedWithTheirOwnSync) {
  const DriftingNode node{50.0, 1.23456e11};
  ClockSyncEstimator matched, naive;
  std::vector<rt::Nanos> history;
  std::mt19937 rng(7);
  std::bernoulli_distribution late(0.1);
  for (int k = 0; k < 2000; ++k) {
    const rt::Nanos sync_k = 5 * rt::kNanosPerSecond + k * rt::kNanosPerMilli;
    history.push_back(sync_k);
    const bool answered_late = k > 0 && late(rng);  // the first answer is on time
    // Arrives after the next SYNC went out: the newest SYNC the master knows is k+1.
    if (answered_late) history.push_back(sync_k + rt::kNanosPerMilli);
    const std::size_t n = std::min<std::size_t>(history.size(), 4);
    matched.add_matched(history.data() + history.size() - n, n, node.stamp(sync_k, 0.0));
    naive.add(history.back(), node.stamp(sync_k, 0.0));
    if (answered_late) history.pop_back();
  }
  EXPECT_NEAR(matched.drift_ppm(), 50.0, 1.0);
  EXPECT_LT(matched.sync_error_ns(), 2000.0);
  // Pairing with the newest SYNC is 1 ms off for every late answer: the line is ruined.
  EXPECT_GT(naive.sync_error_ns() + std::abs(naive.drift_ppm() - 50.0) * 1e3, 10'000.0);
}

TEST(ClockSync, AFirstAnswerThatIsLateDoesNotSeedTheFit) {
  const DriftingNode node{-30.0, 7e9};
  ClockSyncEstimator e;
  std::vector<rt::Nanos> history = {0, rt::kNanosPerMilli};
  // The very first stamp is of SYNC 0 but arrives beside SYNC 1.
  e.add_matched(history.data(), 2, node.stamp(0, 0.0));
  for (int k = 2; k < 1000; ++k) {
    history.push_back(k * rt::kNanosPerMilli);
    const std::size_t n = std::min<std::size_t>(history.size(), 4);
    e.add_matched(history.data() + history.size() - n, n, node.stamp(k * rt::kNanosPerMilli, 0.0));
  }
  EXPECT_NEAR(e.drift_ppm(), -30.0, 1.0);
  EXPECT_LT(e.sync_error_ns(), 2000.0);
  const rt::Nanos t = 1000 * rt::kNanosPerMilli;
  EXPECT_LT(std::abs(static_cast<double>(e.to_master(node.stamp(t, 0.0)) - t)), 2000.0);
}

TEST(ClockSync, AStepInTheNodeClockIsReportedThenRelearned) {
  ClockSyncEstimator e;
  std::vector<rt::Nanos> history;
  double step_ns = 0.0, error_after_step = 0.0;
  for (int k = 0; k < 600; ++k) {
    const rt::Nanos t = k * rt::kNanosPerMilli;
    history.push_back(t);
    if (k == 300) step_ns = 400'000.0;  // the node's clock jumps 400 µs
    const DriftingNode node{0.0, 1e9 + step_ns};
    const std::size_t n = std::min<std::size_t>(history.size(), 4);
    e.add_matched(history.data() + history.size() - n, n, node.stamp(t, 0.0));
    if (k == 300) error_after_step = e.sync_error_ns();
  }
  EXPECT_NEAR(error_after_step, 400'000.0, 1500.0) << "the step shows as sync error";
  EXPECT_LT(e.sync_error_ns(), 1500.0) << "and is learned again after kMaxRejects stamps";
  EXPECT_NEAR(e.offset_ns(), 1e9 + 400'000.0, 1500.0);
}

}  // namespace
}  // namespace motion::drivers::canopen
