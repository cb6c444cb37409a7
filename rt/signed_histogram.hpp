#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "rt/time.hpp"

namespace motion::rt {

/// Fixed-size histogram of a signed duration (a phase error: early is negative, late positive).
/// kBins bins of `bin_ns` each, centred on zero: bin i holds [(i − kBins/2)·bin_ns,
/// (i − kBins/2 + 1)·bin_ns), so zero is the lower edge of bin kBins/2 and a value's bin is
/// floor(value / bin_ns) + kBins/2, negative values included. Values below the first bin or at or
/// above the last are counted apart (underflow, overflow); min, max, mean and max |value| are
/// exact. Percentiles report the upper edge of their bin (never optimistic); the ones of |value|
/// fold the two halves onto each other (the bins are symmetric about zero). Allocation-free and
/// RT-safe.
class SignedHistogram {
 public:
  static constexpr std::size_t kBins = 2048;
  static constexpr std::int64_t kZeroBin = static_cast<std::int64_t>(kBins / 2);

  SignedHistogram() noexcept = default;  ///< 100 ns bins
  explicit SignedHistogram(Nanos bin_ns) noexcept : bin_ns_(bin_ns > 0 ? bin_ns : 1) {}

  /// Adds one sample. RT-safe.
  void record(Nanos value) noexcept;
  void reset() noexcept;

  std::uint64_t count() const noexcept { return count_; }
  Nanos min() const noexcept { return count_ ? min_ : 0; }
  Nanos max() const noexcept { return count_ ? max_ : 0; }
  Nanos max_abs() const noexcept { return count_ ? max_abs_ : 0; }
  double mean() const noexcept { return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0; }
  Nanos bin_ns() const noexcept { return bin_ns_; }
  /// Lower edge of bin i: (i − kBins/2)·bin_ns.
  Nanos lower_edge(std::size_t i) const noexcept { return (static_cast<std::int64_t>(i) - kZeroBin) * bin_ns_; }
  std::uint64_t bin(std::size_t i) const noexcept { return i < kBins ? bins_[i] : 0; }
  std::uint64_t underflow() const noexcept { return underflow_; }
  std::uint64_t overflow() const noexcept { return overflow_; }

  /// The value below which a fraction `p` (0..1) of the samples lie: the upper edge of its bin,
  /// min when it falls in the underflow, max in the overflow. RT-safe.
  Nanos percentile(double p) const noexcept;
  /// The same for |value|. RT-safe.
  Nanos abs_percentile(double p) const noexcept;

 private:
  Nanos bin_ns_ = 100;
  std::uint64_t count_ = 0, underflow_ = 0, overflow_ = 0;
  Nanos sum_ = 0;
  Nanos min_ = std::numeric_limits<Nanos>::max();
  Nanos max_ = std::numeric_limits<Nanos>::min();
  Nanos max_abs_ = 0;
  std::array<std::uint64_t, kBins> bins_{};
};

}  // namespace motion::rt
