#include "control/compliant/servo_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace motion::control {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("servo: " + what);
}

}  // namespace

StandardServo::StandardServo(Eigen::Index axes, const ServoParams& params) : params_(params), n_(axes) {
  require(axes > 0 && axes <= kMaxJoints, "axes must be 1 … " + std::to_string(kMaxJoints));
  require(std::isfinite(params.interface_period_s) && params.interface_period_s > 0.0, "interface_period_s must be > 0");
  require(params.ticks_per_interface >= 1, "ticks_per_interface must be >= 1");
  require(params.delay_cycles >= 0 && params.delay_cycles <= kMaxServoDelayCycles,
          "delay_cycles must be 0 … " + std::to_string(kMaxServoDelayCycles));
  require(std::isfinite(params.position_gain_1_s) && params.position_gain_1_s > 0.0, "position_gain_1_s must be > 0");
  require(std::isfinite(params.velocity_bandwidth_rad_s) && params.velocity_bandwidth_rad_s > 0.0,
          "velocity_bandwidth_rad_s must be > 0");
  require(std::isfinite(params.velocity_integral_rad_s) && params.velocity_integral_rad_s >= 0.0,
          "velocity_integral_rad_s must be >= 0");
  require(std::isfinite(params.command_filter_s) && params.command_filter_s >= 0.0, "command_filter_s must be >= 0");
  require(std::isfinite(params.encoder_resolution_m) && params.encoder_resolution_m > 0.0,
          "encoder_resolution_m must be > 0");
  require(std::isfinite(params.velocity_filter_s) && params.velocity_filter_s >= 0.0, "velocity_filter_s must be >= 0");
  require(params.axis_mass_kg.size() == axes && params.axis_mass_kg.allFinite() && (params.axis_mass_kg.array() > 0.0).all(),
          "axis_mass_kg needs one value > 0 per axis");
  require(params.force_limit_n.size() == axes && params.force_limit_n.allFinite() && (params.force_limit_n.array() > 0.0).all(),
          "force_limit_n needs one value > 0 per axis");
  for (auto& c : ring_) c.setZero(axes);
  reference_.setZero(axes);
  measured_.setZero(axes);
  previous_.setZero(axes);
  velocity_.setZero(axes);
  integral_.setZero(axes);
  force_.setZero(axes);
}

void StandardServo::reset(const JointVector& q, const JointVector& hold_n) noexcept {
  for (auto& c : ring_) c = q;
  head_ = 0;
  reference_ = q;
  measured_ = q;
  previous_ = q;
  velocity_.setZero(n_);
  // The PI output is M̂ ω_v (e_v + I): holding `hold_n` at rest needs I = hold / (M̂ ω_v).
  integral_ = hold_n.cwiseQuotient(params_.axis_mass_kg) / params_.velocity_bandwidth_rad_s;
  force_ = hold_n;
}

void StandardServo::command(const JointVector& q_c) noexcept {
  head_ = (head_ + 1) % static_cast<int>(ring_.size());
  ring_[head_] = q_c;
}

const JointVector& StandardServo::update(int tick, const JointVector& position_m) noexcept {
  const int size = static_cast<int>(ring_.size());
  const JointVector& to = ring_[(head_ - params_.delay_cycles + size) % size];
  const JointVector& from = ring_[(head_ - params_.delay_cycles - 1 + 2 * size) % size];
  const double ts = servo_period_s();
  const double s = static_cast<double>(tick + 1) / params_.ticks_per_interface;
  const double q = params_.encoder_resolution_m;
  for (Eigen::Index i = 0; i < n_; ++i) {
    const double interpolated = from[i] + s * (to[i] - from[i]);
    const double filter = params_.command_filter_s > 0.0 ? ts / (params_.command_filter_s + ts) : 1.0;
    reference_[i] += filter * (interpolated - reference_[i]);
    measured_[i] = q * std::round(position_m[i] / q);
    const double raw_velocity = (measured_[i] - previous_[i]) / ts;
    previous_[i] = measured_[i];
    const double vf = params_.velocity_filter_s > 0.0 ? ts / (params_.velocity_filter_s + ts) : 1.0;
    velocity_[i] += vf * (raw_velocity - velocity_[i]);

    const double velocity_error = params_.position_gain_1_s * (reference_[i] - measured_[i]) - velocity_[i];
    const double gain = params_.axis_mass_kg[i] * params_.velocity_bandwidth_rad_s;
    const double next_integral = integral_[i] + params_.velocity_integral_rad_s * ts * velocity_error;
    const double unclamped = gain * (velocity_error + next_integral);
    const double limit = params_.force_limit_n[i];
    // Conditional integration: the integrator only moves while the output is inside its limit.
    if (std::abs(unclamped) <= limit) integral_[i] = next_integral;
    force_[i] = std::clamp(gain * (velocity_error + integral_[i]), -limit, limit);
  }
  return force_;
}

}  // namespace motion::control
