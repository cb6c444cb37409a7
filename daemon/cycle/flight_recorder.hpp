#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "daemon/cycle/cycle_sample.hpp"

namespace motion::daemon {

/// The last N cycles of every group (every axis of it), kept in a ring that the RT side fills
/// and the non-RT side reads after a fault (libfranka keeps such a log for its fault reports).
/// All memory is allocated by the constructor; `record` only copies into a fixed slot.
///
/// Reading uses a freeze handshake instead of locks: the reader asks for a freeze, the RT side
/// stops writing at its next record and says so, the reader copies and releases. Cycles that
/// arrive while frozen are not recorded (and are counted); the ring is never half-written
/// under the reader, so the copy is consistent and race-free.
class FlightRecorder {
 public:
  FlightRecorder(std::size_t groups, std::size_t cycles);

  /// RT-safe: one group's sample of one cycle. Samples of unknown groups are ignored.
  void record(const CycleSample& sample) noexcept;

  /// Non-RT reader side.
  void request_freeze() noexcept;
  /// True once the RT side has stopped writing; the ring may then be read.
  bool frozen() const noexcept;
  /// The group's recorded cycles, oldest first. Only while frozen().
  std::vector<CycleSample> snapshot(std::size_t group) const;
  /// For when no RT writer runs any more (the loop has ended): readable at once.
  void freeze_without_writer() noexcept { acked_.store(requested_.load(std::memory_order_relaxed), std::memory_order_release); }
  /// Lets the RT side write again.
  void release() noexcept;

  std::size_t groups() const noexcept { return groups_; }
  std::size_t capacity() const noexcept { return cycles_; }
  /// Samples not recorded because the ring was frozen. Any thread.
  std::uint64_t skipped() const noexcept { return skipped_.load(std::memory_order_relaxed); }

 private:
  std::size_t groups_;
  std::size_t cycles_;
  std::vector<CycleSample> ring_;       ///< groups_ × cycles_
  std::vector<std::uint64_t> written_;  ///< samples written per group (next slot = written % cycles)
  // A freeze is a generation number, so a late acknowledgement of an old freeze can never pass
  // for the current one. requested_ (reader → RT) and released_ (reader → RT) are release/
  // acquire: the reader's copy happens before RT writes again. acked_ (RT → reader) is
  // release/acquire: RT's last writes happen before the reader's copy.
  std::atomic<std::uint64_t> requested_{0};
  std::atomic<std::uint64_t> released_{0};
  std::atomic<std::uint64_t> acked_{0};
  std::atomic<std::uint64_t> skipped_{0};  ///< relaxed: a counter
};

}  // namespace motion::daemon
