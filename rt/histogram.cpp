#include "rt/histogram.hpp"

#include <algorithm>
#include <cmath>

namespace motion::rt {

void Histogram::record(Nanos value) noexcept {
  const Nanos clamped = std::max<Nanos>(value, 0);
  const auto index = static_cast<std::size_t>(std::min<Nanos>(clamped / bin_ns_, kBins));
  ++bins_[index];
  ++count_;
  sum_ += value;
  min_ = std::min(min_, value);
  max_ = std::max(max_, value);
}

void Histogram::reset() noexcept {
  bins_.fill(0);
  count_ = 0;
  sum_ = 0;
  min_ = std::numeric_limits<Nanos>::max();
  max_ = std::numeric_limits<Nanos>::min();
}

Nanos Histogram::percentile(double p) const noexcept {
  if (count_ == 0) {
    return 0;
  }
  const double clamped = std::clamp(p, 0.0, 1.0);
  const auto rank = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= rank) {
      return std::min(static_cast<Nanos>(i + 1) * bin_ns_, max_);
    }
  }
  return max_;
}

}  // namespace motion::rt
