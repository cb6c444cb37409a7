#include "rt/signed_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace motion::rt {
namespace {

std::uint64_t rank_of(double p, std::uint64_t count) noexcept {
  const double clamped = std::clamp(p, 0.0, 1.0);
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(count))));
}

/// floor(a / b) for b > 0 (C++ division truncates towards zero).
std::int64_t floor_div(std::int64_t a, std::int64_t b) noexcept {
  const std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

}  // namespace

void SignedHistogram::record(Nanos value) noexcept {
  const std::int64_t i = floor_div(value, bin_ns_) + kZeroBin;
  if (i < 0) {
    ++underflow_;
  } else if (i >= static_cast<std::int64_t>(kBins)) {
    ++overflow_;
  } else {
    ++bins_[static_cast<std::size_t>(i)];
  }
  ++count_;
  sum_ += value;
  min_ = std::min(min_, value);
  max_ = std::max(max_, value);
  max_abs_ = std::max(max_abs_, value < 0 ? -value : value);
}

void SignedHistogram::reset() noexcept {
  bins_.fill(0);
  count_ = underflow_ = overflow_ = 0;
  sum_ = 0;
  min_ = std::numeric_limits<Nanos>::max();
  max_ = std::numeric_limits<Nanos>::min();
  max_abs_ = 0;
}

Nanos SignedHistogram::percentile(double p) const noexcept {
  if (count_ == 0) return 0;
  const std::uint64_t rank = rank_of(p, count_);
  std::uint64_t seen = underflow_;
  if (seen >= rank) return min_;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= rank) return std::min(lower_edge(i) + bin_ns_, max_);
  }
  return max_;
}

Nanos SignedHistogram::abs_percentile(double p) const noexcept {
  if (count_ == 0) return 0;
  const std::uint64_t rank = rank_of(p, count_);
  // |value| in [j·bin, (j+1)·bin]: bin kZeroBin + j (non-negative values) and kZeroBin − 1 − j
  // (negative ones); under- and overflow are both beyond the last j.
  std::uint64_t seen = 0;
  const auto half = static_cast<std::size_t>(kZeroBin);
  for (std::size_t j = 0; j < half; ++j) {
    seen += bins_[half + j] + bins_[half - 1 - j];
    if (seen >= rank) return std::min(static_cast<Nanos>(j + 1) * bin_ns_, max_abs_);
  }
  return max_abs_;
}

}  // namespace motion::rt
