#include "drivers/cia402/drive_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace motion::drivers::cia402 {
namespace {
constexpr rt::Nanos kSubstep = 100 * rt::kNanosPerMicro;
}  // namespace

double DriveModel::rad_per_count() const noexcept { return 2.0 * std::numbers::pi / plant_.counts_per_rev; }

void DriveModel::power_up(rt::Nanos now, std::int8_t mode) noexcept {
  plant_t_ = now;
  dsm_ = DeviceStateMachine{};
  dsm_.power_up_done();
  mode_display_ = mode;
}

void DriveModel::quick_stop_or_disable() noexcept {
  dsm_.on_controlword(dsm_.state() == DriveState::kOperationEnabled ? controlword::kQuickStop
                                                                     : controlword::kDisableVoltage);
  qs_v_ref_ = v_;
}

void DriveModel::raise_fault(std::uint16_t code) noexcept {
  error_code_ = code;
  dsm_.raise_fault();
  qs_v_ref_ = v_;
}

void DriveModel::advance_to(rt::Nanos now, const DriveObjects& objects) noexcept {
  const double dt = rt::to_seconds(kSubstep);
  const double decel = static_cast<double>(objects.quick_stop_decel_counts_s2) * rad_per_count();
  const double rated_nm = static_cast<double>(objects.rated_torque_mnm) * 1e-3;
  const double tau_max = plant_.torque_limit_permille * 1e-3 * rated_nm;
  while (plant_t_ + kSubstep <= now) {
    plant_t_ += kSubstep;
    const DriveState s = dsm_.state();
    if (static_cast<std::uint8_t>(s) != prev_state_) {
      if (s == DriveState::kQuickStopActive || s == DriveState::kFaultReactionActive) qs_v_ref_ = v_;
      if (s == DriveState::kOperationEnabled) integ_ = 0.0;
      prev_state_ = static_cast<std::uint8_t>(s);
    }
    double tau = 0.0;
    if (s == DriveState::kOperationEnabled) {
      switch (mode_display_) {
        case 8: {
          const double v_ff = (target_q_ - prev_target_q_) / sync_interval_s_;
          tau = plant_.position_kp * (target_q_ - q_) + plant_.position_kd * (v_ff - v_);
          break;
        }
        case 9: {
          const double err = target_v_ - v_;
          integ_ += err * dt;
          tau = plant_.velocity_kp * err + plant_.velocity_ki * integ_;
          break;
        }
        default: tau = target_tau_; break;
      }
    } else if (s == DriveState::kQuickStopActive || s == DriveState::kFaultReactionActive) {
      const double step = decel * dt;
      qs_v_ref_ = std::abs(qs_v_ref_) <= step ? 0.0 : qs_v_ref_ - std::copysign(step, qs_v_ref_);
      tau = plant_.inertia_kgm2 * 300.0 * (qs_v_ref_ - v_);
      if (qs_v_ref_ == 0.0 && std::abs(v_) < 0.01) {
        if (s == DriveState::kQuickStopActive) dsm_.quick_stop_done();
        else dsm_.fault_reaction_done();
      }
    } else {
      v_ = 0.0;  // brake engaged
      tau_ = 0.0;
      continue;
    }
    tau = std::clamp(tau, -tau_max, tau_max);
    tau_ = tau;
    const double friction = plant_.viscous_nms * v_ + plant_.coulomb_nm * std::tanh(v_ / 0.01);
    v_ += (tau - friction) / plant_.inertia_kgm2 * dt;
    q_ += v_ * dt;
  }
}

DriveSample DriveModel::on_sync(rt::Nanos now, const DriveTargets* targets, std::int8_t requested_mode,
                                const DriveObjects& objects) noexcept {
  // The feed-forward velocity divides by the real SYNC interval: a late SYNC is not a fast target.
  if (last_sync_ns_ != 0 && now > last_sync_ns_) {
    sync_interval_s_ = std::clamp(rt::to_seconds(now - last_sync_ns_), 2e-4, 0.02);
  }
  last_sync_ns_ = now;
  advance_to(now, objects);
  if (targets != nullptr) {
    dsm_.on_controlword(targets->controlword);
    if (targets->has_position) {
      prev_target_q_ = target_q_;
      target_q_ = targets->position_counts * rad_per_count();
    }
    if (targets->has_velocity) target_v_ = targets->velocity_counts_s * rad_per_count();
    if (targets->has_torque) {
      target_tau_ = targets->torque_permille * 1e-6 * static_cast<double>(objects.rated_torque_mnm);
    }
  }
  if (dsm_.state() != DriveState::kOperationEnabled) {
    target_q_ = prev_target_q_ = q_;  // a drive that is not enabled follows its own position
  }
  // The drive takes a new mode at the SYNC (a real one only while not producing torque in it).
  if (requested_mode >= 8 && requested_mode <= 10) mode_display_ = requested_mode;

  std::uint16_t extra = 0;
  const bool enabled = dsm_.state() == DriveState::kOperationEnabled;
  if (enabled) extra |= 0x1000;  // drive follows the command value
  const bool at_target = std::abs(target_q_ - q_) < 100 * rad_per_count() && std::abs(v_) < 0.05;
  target_reached_delay_ = at_target ? target_reached_delay_ + 1 : 0;
  if (at_target && (!objects.late_target_reached || target_reached_delay_ > 50)) extra |= 0x0400;
  if (enabled && mode_display_ == 8 &&
      std::abs(target_q_ - q_) > static_cast<double>(objects.following_window_counts) * rad_per_count()) {
    extra |= 0x2000;  // following error
  }
  DriveSample s;
  s.statusword = dsm_.statusword(extra);
  s.mode_display = mode_display_;
  s.position_counts = static_cast<std::int32_t>(std::llround(q_ / rad_per_count()));
  s.velocity_counts_s = static_cast<std::int32_t>(std::llround(v_ / rad_per_count()));
  s.torque_permille = static_cast<std::int16_t>(std::clamp<long long>(
      std::llround(tau_ / (static_cast<double>(objects.rated_torque_mnm) * 1e-6)), -32768, 32767));
  s.error_code = error_code_;
  return s;
}

}  // namespace motion::drivers::cia402
