#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "rt/histogram.hpp"

namespace motion::rt {
namespace {

TEST(Histogram, PercentilesBoundTheExactOrderStatistics) {
  Histogram h(1000);
  std::mt19937 rng(42);
  std::lognormal_distribution<double> dist(9.0, 0.8);  // a latency-like tail, ~8 µs median
  std::vector<Nanos> samples;
  for (int i = 0; i < 100000; ++i) {
    const auto v = static_cast<Nanos>(dist(rng));
    samples.push_back(v);
    h.record(v);
  }
  std::sort(samples.begin(), samples.end());
  for (double p : {0.5, 0.9, 0.99, 0.999}) {
    const Nanos exact = samples[static_cast<std::size_t>(std::ceil(p * static_cast<double>(samples.size()))) - 1];
    const Nanos reported = h.percentile(p);
    EXPECT_GE(reported, exact) << p;           // never optimistic
    EXPECT_LT(reported - exact, 1000) << p;    // within one bin
  }
  EXPECT_EQ(h.max(), samples.back());
  EXPECT_EQ(h.min(), samples.front());
  EXPECT_EQ(h.count(), samples.size());
}

TEST(Histogram, OverflowReportsTheExactMax) {
  Histogram h(1000);
  for (int i = 0; i < 98; ++i) h.record(500);
  h.record(50'000'000);
  h.record(70'000'000);
  EXPECT_EQ(h.overflow(), 2u);
  EXPECT_EQ(h.percentile(0.995), 70'000'000);
  EXPECT_EQ(h.percentile(0.5), 1000);  // the upper edge of the bin that holds the median
}

}  // namespace
}  // namespace motion::rt
