#include "drivers/ethercat/dc_lock.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace motion::drivers::ethercat {

void DcMasterLock::reset(double rate) noexcept {
  integ_ = rate;
  reset_statistics();
}

void DcMasterLock::reset_statistics() noexcept {
  last_ = sum_ = max_abs_ = 0.0;
  n_ = 0;
  hist_.reset();
}

double DcMasterLock::update(std::int64_t reference_ns, rt::Nanos master_ns, rt::Nanos mono_ns, rt::Nanos dt_ns,
                            rt::SteeredClock* clock) noexcept {
  const double e = static_cast<double>(reference_ns - master_ns);
  last_ = e;
  sum_ += e;
  ++n_;
  max_abs_ = std::max(max_abs_, std::abs(e));
  hist_.record(static_cast<rt::Nanos>(std::llround(e)));
  if (clock != nullptr) {
    const double wn = 2.0 * std::numbers::pi * p_.natural_hz;
    const double kp = 2.0 * p_.damping * wn, ki = wn * wn;
    const double e_s = std::clamp(e, -static_cast<double>(p_.clamp_ns), static_cast<double>(p_.clamp_ns)) * 1e-9;
    const double dt = std::clamp(rt::to_seconds(dt_ns), 0.0, 0.1);
    integ_ = std::clamp(integ_ + ki * e_s * dt, -rt::SteeredClock::kMaxRate, rt::SteeredClock::kMaxRate);
    // Sys ahead of master (e > 0): the master time base runs faster until it has caught up.
    clock->set_rate(integ_ + kp * e_s, mono_ns);
  }
  return e;
}

}  // namespace motion::drivers::ethercat
