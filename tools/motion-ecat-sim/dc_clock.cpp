#include "tools/motion-ecat-sim/dc_clock.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace motion::ecatsim {
namespace {
// The drift loop: ωn = 2π·10 rad/s, ζ = 1 (Kp = 2ζωn, Ki = ωn²): it settles a ±200 ppm mismatch in
// well under a second of 1 kHz updates and is stable for update intervals up to ~10 ms.
constexpr double kWn = 2.0 * std::numbers::pi * 10.0;
constexpr double kKp = 2.0 * kWn;
constexpr double kKi = kWn * kWn;
}  // namespace

DcClock::DcClock(double drift_ppm, rt::Nanos mono_now) noexcept : drift_(drift_ppm * 1e-6), mono0_(mono_now) {}

std::uint64_t DcClock::local(rt::Nanos mono) const noexcept {
  const double d = static_cast<double>(mono - mono0_);
  return static_cast<std::uint64_t>(std::llround(local0_ + d * (1.0 + drift_ + corr_)));
}

rt::Nanos DcClock::mono_at_system(std::uint64_t sys) const noexcept {
  const double local_target = static_cast<double>(static_cast<std::int64_t>(sys - offset_));
  return mono0_ + static_cast<rt::Nanos>(std::llround((local_target - local0_) / (1.0 + drift_ + corr_)));
}

void DcClock::set_rate(double correction, rt::Nanos mono) noexcept {
  local0_ += static_cast<double>(mono - mono0_) * (1.0 + drift_ + corr_);
  mono0_ = mono;
  corr_ = std::clamp(correction, -kMaxCorrection, kMaxCorrection);
}

void DcClock::on_reference(std::uint64_t received, rt::Nanos mono) noexcept {
  diff_ = static_cast<std::int64_t>(system(mono) - (received + delay_));
  const double e = -static_cast<double>(diff_) * 1e-9;  // local ahead → slow down
  const double dt = last_update_ == 0 ? 0.0 : std::clamp(rt::to_seconds(mono - last_update_), 0.0, 0.01);
  last_update_ = mono;
  // A difference of more than 100 µs is a fresh offset, not drift: the loop would only wind up.
  if (std::abs(static_cast<double>(diff_)) > 100e3) return;
  integ_ = std::clamp(integ_ + kKi * e * dt, -kMaxCorrection, kMaxCorrection);
  set_rate(integ_ + kKp * e, mono);
}

}  // namespace motion::ecatsim
