#pragma once

#include "rt/clock.hpp"

namespace motion::drivers::canopen {

/// CLOCK_REALTIME − CLOCK_MONOTONIC as the port keeps it for moving kernel frame stamps onto the
/// cycle's clock. Each measurement is a wall-clock read bracketed by two monotonic reads, so the
/// true offset lies within half the bracket of the estimate. Where a system call is slow
/// (user-mode Linux: tens of µs) the bracket varies from read to read, and every change of the
/// kept offset would shift frame times against a node's clock, so a new measurement replaces the
/// kept one only when it is tighter, or when the two brackets do not overlap: then the wall clock
/// has moved (a step, or an NTP slew adding up) by more than either measurement can be wrong, and
/// the kept offset is the wrong one however wide the new bracket. RT-safe.
class WallClockOffset {
 public:
  /// Offers a measurement: the wall-clock time `real` read between the monotonic reads `m1` and
  /// `m2`. Returns true when it became the kept offset.
  bool offer(rt::Nanos m1, rt::Nanos real, rt::Nanos m2) noexcept {
    const rt::Nanos window = m2 > m1 ? m2 - m1 : 1;
    const rt::Nanos offset = real - (m1 + (m2 - m1) / 2);
    const rt::Nanos change = offset > offset_ ? offset - offset_ : offset_ - offset;
    const bool disjoint = 2 * change > window + window_;
    if (window_ != 0 && window >= window_ && !disjoint) return false;
    offset_ = offset;
    window_ = window;
    return true;
  }
  rt::Nanos offset() const noexcept { return offset_; }
  /// The kept measurement's bracket (0 before the first): the offset is good to half of it.
  rt::Nanos window() const noexcept { return window_; }

 private:
  rt::Nanos offset_ = 0;
  rt::Nanos window_ = 0;
};

}  // namespace motion::drivers::canopen
