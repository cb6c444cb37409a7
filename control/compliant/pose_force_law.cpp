#include "control/compliant/pose_force_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motion::control {

PoseForceLaw::PoseForceLaw(const PoseForceLawConfig& config) : config_(config) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("pose force law: ") + what);
  };
  require(config.sensor_compliance_m_n.allFinite() && (config.sensor_compliance_m_n.array() > 0.0).all(),
          "sensor_compliance_m_n must be > 0 on every axis");
  require(config.environment_compliance_m_n.allFinite() && (config.environment_compliance_m_n.array() >= 0.0).all(),
          "environment_compliance_m_n must be >= 0");
  require(std::isfinite(config.max_speed_m_s) && config.max_speed_m_s > 0.0, "max_speed_m_s must be > 0");
  require(std::isfinite(config.period_s) && config.period_s > 0.0, "period_s must be > 0");
  require(config.tool.rest.allFinite() && config.tool.acceleration_gain.allFinite(), "the tool inertia must be finite");
  require(config.tool.span >= 1 && config.tool.span <= kMaxAccelerationSpan, "the tool inertia's span must be 1 … 16");
}

void PoseForceLaw::reset(const Vec3& arm_m) noexcept { command_ = arm_m; }

void PoseForceLaw::set_force_axis(int axis, bool on, double from_m) noexcept {
  if (axis < 0 || axis >= 3) return;
  config_.force_axes[static_cast<std::size_t>(axis)] = on;
  if (on && std::isfinite(from_m)) command_[axis] = from_m;
}

void PoseForceLaw::set_max_speed(double speed_m_s) noexcept {
  if (std::isfinite(speed_m_s) && speed_m_s > 0.0) config_.max_speed_m_s = speed_m_s;
}

bool PoseForceLaw::update(const Vec3& arm_m, const Vec6& displacement, const Vec3& arm_acceleration_m_s2,
                          const Vec3& reference_m, const Vec3& desired_force_n, PoseForceLawOutput& out) noexcept {
  if (!arm_m.allFinite() || !displacement.allFinite() || !arm_acceleration_m_s2.allFinite() || !reference_m.allFinite() ||
      !desired_force_n.allFinite()) {
    out.command_m = command_;
    return false;
  }
  const Vec3 free_space = config_.tool.predict(arm_acceleration_m_s2).head<3>();
  const Vec3 contact = displacement.head<3>() - free_space;
  const Vec3 ct = total_compliance();
  const double step = config_.max_speed_m_s * config_.period_s;
  for (int i = 0; i < 3; ++i) {
    if (!config_.force_axes[i]) {
      command_[i] = reference_m[i];
      continue;
    }
    const double gain = config_.form == ContactDisplacement::kTotal ? ct[i] / config_.sensor_compliance_m_n[i] : 1.0;
    const double wanted = arm_m[i] + gain * contact[i] - ct[i] * desired_force_n[i];
    command_[i] += std::clamp(wanted - command_[i], -step, step);
  }
  out.command_m = command_;
  out.free_space_m = free_space;
  out.target_m = command_;
  for (int i = 0; i < 3; ++i) {
    if (config_.force_axes[i]) out.target_m[i] += free_space[i];
  }
  out.sensed_force_n = contact.cwiseQuotient(config_.sensor_compliance_m_n);
  return true;
}

}  // namespace motion::control
