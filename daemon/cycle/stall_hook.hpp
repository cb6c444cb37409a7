#pragma once

#include <atomic>
#include <cstdint>

#include "rt/cycle_loop.hpp"

namespace motion::daemon {

/// TEST HOOK (rt.test_stall_after_cycles), never for production: wraps the cycle task and, from
/// cycle `after` on, blocks inside the cycle as a hung driver call would, so the loop's cycle
/// counter stops and the watchdog must starve. `release()` (the second stop signal) ends the
/// stall so the process can still exit cleanly. Deliberately not RT-safe while stalled.
class StallHook final : public rt::CycleTask {
 public:
  StallHook(rt::CycleTask& inner, std::uint64_t after) noexcept : inner_(inner), after_(after) {}

  bool run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes& phases) noexcept override;

  /// Any thread.
  void release() noexcept { released_.store(true, std::memory_order_relaxed); }
  bool stalled() const noexcept { return stalled_.load(std::memory_order_relaxed); }

 private:
  rt::CycleTask& inner_;
  std::uint64_t after_;
  // Relaxed: plain flags, nothing is published behind them.
  std::atomic<bool> released_{false};
  std::atomic<bool> stalled_{false};
};

}  // namespace motion::daemon
