#include "rt/steered_clock.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <ctime>

namespace motion::rt {

Nanos SteeredClock::to_master(Nanos mono) const noexcept {
  const Nanos d = mono - mono0_;
  return master0_ + d + static_cast<Nanos>(std::llround(static_cast<double>(d) * rate_));
}

Nanos SteeredClock::to_mono(Nanos master) const noexcept {
  const Nanos d = master - master0_;
  return mono0_ + static_cast<Nanos>(std::llround(static_cast<double>(d) / (1.0 + rate_)));
}

void SteeredClock::set_rate(double rate, Nanos mono_now) noexcept {
  master0_ = to_master(mono_now);
  mono0_ = mono_now;
  rate_ = std::clamp(rate, -kMaxRate, kMaxRate);
}

void SteeredClock::set(Nanos mono0, Nanos master0, double rate) noexcept {
  mono0_ = mono0;
  master0_ = master0;
  rate_ = std::clamp(rate, -kMaxRate, kMaxRate);
}

void SteeredClock::sleep_until(Nanos deadline) noexcept {
  const Nanos mono = to_mono(deadline);
  timespec ts{static_cast<time_t>(mono / kNanosPerSecond), static_cast<long>(mono % kNanosPerSecond)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace motion::rt
