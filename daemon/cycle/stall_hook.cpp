#include "daemon/cycle/stall_hook.hpp"

#include <ctime>

namespace motion::daemon {

bool StallHook::run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes& phases) noexcept {
  if (timing.cycle >= after_ && !released_.load(std::memory_order_relaxed)) {
    stalled_.store(true, std::memory_order_relaxed);
    while (!released_.load(std::memory_order_relaxed)) {
      timespec ms{0, 1'000'000};
      nanosleep(&ms, nullptr);
    }
    return false;  // released: end the loop, the run is over
  }
  return inner_.run_cycle(timing, phases);
}

}  // namespace motion::daemon
