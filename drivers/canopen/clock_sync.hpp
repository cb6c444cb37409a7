#pragma once

#include <array>
#include <cstdint>

#include "rt/time.hpp"

namespace motion::drivers::canopen {

/// Distributed-clock style estimate of one node's clock against the master's.
/// Each sample pairs the master's time of a SYNC with the node's own time stamp of the same SYNC
/// (1013h, µs, wrapping at 2³²). A least-squares line over a sliding window gives
///   node_time ≈ offset + (1 + drift) · master_time,
/// the sync error is how far the latest sample lies from the line fitted before it arrived.
/// Fixed-size window, no allocation: RT-safe.
class ClockSyncEstimator {
 public:
  static constexpr std::size_t kWindow = 256;

  /// Adds one pair. RT-safe.
  void add(rt::Nanos master_ns, std::uint32_t node_us) noexcept;
  /// Adds a node stamp whose SYNC is one of the recent `syncs` (master times, oldest first):
  /// a drive that answers late puts its stamp of SYNC k beside SYNC k+1 on the wire. Once the line
  /// is fitted, the stamp goes with the SYNC it predicts best; before, with the newest, unless it
  /// jumps from the previous stamp's offset. A stamp that fits no SYNC within a quarter of their
  /// spacing is not added but shows as the sync error; kMaxRejects in a row start the fit afresh
  /// (the node's clock stepped). RT-safe.
  void add_matched(const rt::Nanos* syncs, std::size_t count, std::uint32_t node_us) noexcept;
  static constexpr std::size_t kMaxRejects = 16;
  void reset() noexcept;

  std::size_t samples() const noexcept { return count_; }
  /// Drift in ppm (node fast = positive). RT-safe.
  double drift_ppm() const noexcept { return drift_ * 1e6; }
  /// Node time minus master time at the latest sample, ns. RT-safe.
  double offset_ns() const noexcept { return offset_at_last_; }
  /// |latest sample − prediction of the line fitted before it|, ns. RT-safe.
  double sync_error_ns() const noexcept { return error_ns_; }
  /// The master time that corresponds to a node time stamp (for sample times). RT-safe.
  rt::Nanos to_master(std::uint32_t node_us) const noexcept;

 private:
  void fit() noexcept;
  /// The node stamp as ns on the unwrapped node time line.
  std::int64_t unwrap(std::uint32_t node_us) const noexcept;
  void push(rt::Nanos master_ns, std::int64_t node_ns) noexcept;
  double predict(double x_s) const noexcept { return intercept_ + slope_ * x_s; }

  std::array<double, kWindow> x_{};  ///< master time since origin, s
  std::array<double, kWindow> y_{};  ///< node minus master since origin, ns
  std::size_t head_ = 0, count_ = 0;
  rt::Nanos origin_master_ = 0;
  std::int64_t origin_node_ns_ = 0;
  std::uint32_t last_node_us_ = 0;
  std::int64_t node_ns_unwrapped_ = 0;
  double intercept_ = 0.0, slope_ = 0.0;  ///< y = intercept + slope·x, slope in ns/s
  double drift_ = 0.0;
  double offset_at_last_ = 0.0;
  double error_ns_ = 0.0;
  bool fitted_ = false;
  double last_candidate_y_ = 0.0;  ///< node − master of the previous stamp with the newest SYNC (bootstrap)
  bool have_candidate_ = false;
  std::size_t rejects_in_row_ = 0;
};

}  // namespace motion::drivers::canopen
