#include "rt/clock.hpp"

#include <cerrno>
#include <ctime>

namespace motion::rt {
namespace {

Nanos read(clockid_t id) noexcept {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<Nanos>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

}  // namespace

Nanos monotonic_now() noexcept { return read(CLOCK_MONOTONIC); }
Nanos realtime_now() noexcept { return read(CLOCK_REALTIME); }

Nanos MonotonicClock::now() noexcept { return monotonic_now(); }

void MonotonicClock::sleep_until(Nanos deadline) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline / kNanosPerSecond);
  ts.tv_nsec = static_cast<long>(deadline % kNanosPerSecond);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void SimClock::sleep_until(Nanos deadline) noexcept {
  Nanos current = now_.load(std::memory_order_relaxed);
  if (deadline > current) {
    now_.store(deadline, std::memory_order_relaxed);
  }
}

}  // namespace motion::rt
