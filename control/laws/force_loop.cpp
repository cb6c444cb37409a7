#include "control/laws/force_loop.hpp"

#include <algorithm>
#include <cmath>

namespace motion::control {

void ForceLoop::reset() noexcept {
  active_ = {};
  target_n_.setZero();
  offset_m_.setZero();
  rate_m_s_.setZero();
}

void ForceLoop::set_target(Eigen::Index axis, double force_n) noexcept {
  active_[axis] = true;
  target_n_[axis] = force_n;
}

void ForceLoop::clear_target(Eigen::Index axis) noexcept {
  active_[axis] = false;
  target_n_[axis] = 0.0;
}

void ForceLoop::update(const TaskVector& wrench, const TaskVector& stiffness, bool hold, double dt_s) noexcept {
  const double vmax = config_.offset_rate_m_s;
  for (Eigen::Index i = 0; i < 3; ++i) {
    double rate = 0.0;
    if (active_[i]) {
      if (!hold) rate = config_.bandwidth_rad_s / stiffness[i] * (wrench[i] - target_n_[i]);
    } else {
      rate = -offset_m_[i] / dt_s;  // back to zero, as fast as the rate bound lets it
    }
    rate = std::clamp(rate, -vmax, vmax);
    const double next = std::clamp(offset_m_[i] + rate * dt_s, -config_.offset_limit_m, config_.offset_limit_m);
    rate_m_s_[i] = (next - offset_m_[i]) / dt_s;
    offset_m_[i] = next;
  }
}

}  // namespace motion::control
