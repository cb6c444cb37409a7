#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "rt/time.hpp"

namespace motion::rt {

/// Fixed-size duration histogram: kBins bins of `bin_ns` each plus one overflow bin, with exact
/// min, max and mean. Percentiles are reported as the upper edge of their bin (never optimistic),
/// or the exact max when they fall in the overflow bin. Allocation-free and RT-safe.
class Histogram {
 public:
  static constexpr std::size_t kBins = 4096;

  explicit Histogram(Nanos bin_ns = kNanosPerMicro) noexcept : bin_ns_(bin_ns > 0 ? bin_ns : 1) {}

  /// Adds one sample. Negative samples (a clock that woke early) count in bin 0. RT-safe.
  void record(Nanos value) noexcept;
  void reset() noexcept;

  std::uint64_t count() const noexcept { return count_; }
  Nanos min() const noexcept { return count_ ? min_ : 0; }
  Nanos max() const noexcept { return count_ ? max_ : 0; }
  double mean() const noexcept { return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0; }
  Nanos bin_ns() const noexcept { return bin_ns_; }
  std::uint64_t bin(std::size_t i) const noexcept { return i <= kBins ? bins_[i] : 0; }
  std::uint64_t overflow() const noexcept { return bins_[kBins]; }

  /// The value below which a fraction `p` (0..1) of the samples lie. RT-safe.
  Nanos percentile(double p) const noexcept;

 private:
  Nanos bin_ns_;
  std::uint64_t count_ = 0;
  Nanos sum_ = 0;
  Nanos min_ = std::numeric_limits<Nanos>::max();
  Nanos max_ = std::numeric_limits<Nanos>::min();
  std::array<std::uint64_t, kBins + 1> bins_{};
};

}  // namespace motion::rt
