#pragma once

#include <atomic>

#include "rt/time.hpp"

namespace motion::rt {

/// The loop's time source, a seam so that tests run the same loop on simulated time.
/// Deadlines are always absolute and monotonic: a step of CLOCK_REALTIME never moves a cycle.
class Clock {
 public:
  virtual ~Clock() = default;
  /// Current time. RT-safe.
  virtual Nanos now() noexcept = 0;
  /// Block until `deadline` (absolute). Returns at once if it has passed. RT-safe.
  virtual void sleep_until(Nanos deadline) noexcept = 0;
  /// True when now() is CLOCK_MONOTONIC itself, so one reading serves both the deadline and
  /// the measurement of work (a clock read is a system call on some platforms, e.g. UML).
  virtual bool is_monotonic() const noexcept { return false; }
};

/// CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME), retried on EINTR.
class MonotonicClock final : public Clock {
 public:
  Nanos now() noexcept override;
  void sleep_until(Nanos deadline) noexcept override;
  bool is_monotonic() const noexcept override { return true; }
};

/// Simulated time that runs as fast as the CPU allows: sleeping jumps to the deadline.
/// `advance` lets a test hook pretend that work took time (to provoke an overrun).
class SimClock final : public Clock {
 public:
  explicit SimClock(Nanos start = 0) noexcept : now_(start) {}
  Nanos now() noexcept override { return now_.load(std::memory_order_relaxed); }
  void sleep_until(Nanos deadline) noexcept override;
  /// Moves time forward by `dt`. RT-safe.
  void advance(Nanos dt) noexcept { now_.fetch_add(dt, std::memory_order_relaxed); }

 private:
  // Relaxed: only the loop thread writes; readers on other threads want a recent value, no ordering.
  std::atomic<Nanos> now_;
};

/// CLOCK_MONOTONIC read directly, for measuring how long work took. RT-safe.
Nanos monotonic_now() noexcept;

/// CLOCK_REALTIME, for wall-clock stamps in telemetry only, never for deadlines. RT-safe.
Nanos realtime_now() noexcept;

}  // namespace motion::rt
