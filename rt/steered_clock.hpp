#pragma once

#include "rt/clock.hpp"

namespace motion::rt {

/// A time base that runs at an adjustable rate against CLOCK_MONOTONIC, so that a loop can be
/// locked to another clock (an EtherCAT reference clock): master(mono) = master₀ + (mono − mono₀)·(1 + rate).
/// Rate changes re-anchor at the current time, so the mapping stays continuous and monotonic and
/// a cycle is never skipped or repeated by a correction. Deadlines are absolute on this time base
/// and slept for on CLOCK_MONOTONIC. One thread only (the loop's): no member is synchronised.
class SteeredClock final : public Clock {
 public:
  /// The largest |rate| accepted; steering beyond it is clamped (500 ppm: far above crystal
  /// tolerances, small enough that no cycle is shortened noticeably).
  static constexpr double kMaxRate = 500e-6;

  Nanos now() noexcept override { return to_master(monotonic_now()); }
  void sleep_until(Nanos deadline) noexcept override;

  /// The master time of a CLOCK_MONOTONIC instant, and back. RT-safe.
  Nanos to_master(Nanos mono) const noexcept;
  Nanos to_mono(Nanos master) const noexcept;

  /// Runs at 1 + rate from `mono_now` on (clamped to ±kMaxRate). RT-safe.
  void set_rate(double rate, Nanos mono_now) noexcept;
  /// Sets the whole mapping; a step, so only before the loop runs. RT-safe.
  void set(Nanos mono0, Nanos master0, double rate) noexcept;
  double rate() const noexcept { return rate_; }

 private:
  Nanos mono0_ = 0;
  Nanos master0_ = 0;
  double rate_ = 0.0;
};

}  // namespace motion::rt
