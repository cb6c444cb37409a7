#include "rt/signed_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rt/histogram.hpp"

namespace motion::rt {
namespace {

TEST(SignedHistogram, ValuesFallInTheBinOfTheirFloor) {
  SignedHistogram h(100);
  const std::size_t z = static_cast<std::size_t>(SignedHistogram::kZeroBin);
  h.record(0);     // [0, 100)
  h.record(99);
  h.record(-1);    // [-100, 0)
  h.record(-100);
  h.record(-101);  // [-200, -100)
  EXPECT_EQ(h.bin(z), 2u);
  EXPECT_EQ(h.bin(z - 1), 2u);
  EXPECT_EQ(h.bin(z - 2), 1u);
  EXPECT_EQ(h.lower_edge(z), 0);
  EXPECT_EQ(h.lower_edge(z - 2), -200);
  EXPECT_EQ(h.min(), -101);
  EXPECT_EQ(h.max(), 99);
  EXPECT_EQ(h.max_abs(), 101);
  EXPECT_DOUBLE_EQ(h.mean(), (0.0 + 99 - 1 - 100 - 101) / 5.0);
}

TEST(SignedHistogram, BeyondTheSpanIsCountedApartAndReportedExactly) {
  SignedHistogram h(100);
  const Nanos span = SignedHistogram::kZeroBin * 100;  // bins cover [-span, span)
  for (int i = 0; i < 96; ++i) h.record(i % 2 == 0 ? 50 : -50);
  h.record(-span);      // the first bin's lower edge: inside
  h.record(-span - 1);  // below
  h.record(span - 1);   // inside
  h.record(span);       // above
  EXPECT_EQ(h.underflow(), 1u);
  EXPECT_EQ(h.overflow(), 1u);
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.percentile(0.0), -span - 1) << "the lowest rank is in the underflow: the exact min";
  EXPECT_EQ(h.percentile(1.0), span) << "the top rank is in the overflow: the exact max";
  EXPECT_EQ(h.abs_percentile(1.0), span + 1);
}

// Against the exact order statistics of the same samples, and |value| against the unsigned
// histogram of |value| (a second implementation).
TEST(SignedHistogram, PercentilesBoundTheExactOrderStatistics) {
  SignedHistogram h(100);
  Histogram abs_h(100);
  std::mt19937 rng(3);
  std::normal_distribution<double> dist(300.0, 2000.0);  // a phase error: biased, both signs
  std::vector<Nanos> v, a;
  for (int i = 0; i < 100000; ++i) {
    const auto x = static_cast<Nanos>(std::llround(dist(rng)));
    v.push_back(x);
    a.push_back(x < 0 ? -x : x);
    h.record(x);
    abs_h.record(x < 0 ? -x : x);
  }
  std::sort(v.begin(), v.end());
  std::sort(a.begin(), a.end());
  const auto exact = [](const std::vector<Nanos>& s, double p) {
    return s[static_cast<std::size_t>(std::ceil(p * static_cast<double>(s.size()))) - 1];
  };
  for (double p : {0.01, 0.1, 0.5, 0.9, 0.99, 0.999}) {
    EXPECT_GE(h.percentile(p), exact(v, p)) << p;  // never optimistic
    EXPECT_LE(h.percentile(p) - exact(v, p), 100) << p;
    EXPECT_GE(h.abs_percentile(p), exact(a, p)) << p;
    EXPECT_LE(h.abs_percentile(p) - exact(a, p), 100) << p;
    // The folded halves bin |value| as the unsigned histogram does, but for the values on a bin
    // edge below zero (−100·j lands in |value| bin j − 1 here, j there): within one bin.
    EXPECT_LE(std::abs(h.abs_percentile(p) - abs_h.percentile(p)), 100) << p;
  }
  double sum = 0.0;
  for (Nanos x : v) sum += static_cast<double>(x);
  EXPECT_NEAR(h.mean(), sum / static_cast<double>(v.size()), 1e-9);
  EXPECT_EQ(h.min(), v.front());
  EXPECT_EQ(h.max(), v.back());
  EXPECT_EQ(h.max_abs(), a.back());
}

TEST(SignedHistogram, ResetForgetsEverything) {
  SignedHistogram h(10);
  h.record(-5);
  h.record(1'000'000);
  h.reset();
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.overflow(), 0u);
  EXPECT_EQ(h.max_abs(), 0);
  EXPECT_EQ(h.percentile(0.5), 0);
  h.record(-5);
  EXPECT_EQ(h.min(), -5);
  EXPECT_EQ(h.max(), -5);
}

}  // namespace
}  // namespace motion::rt
