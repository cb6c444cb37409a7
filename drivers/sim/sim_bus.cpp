#include "drivers/sim/sim_bus.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace motion::drivers {

using cia402::DriveState;

SimBus::SimBus(const SimBusParams& params, std::unique_ptr<control::Plant> plant)
    : params_(params), plant_(std::move(plant)) {
  if (!plant_) throw std::invalid_argument("sim bus '" + params_.name + "': no plant");
  if (static_cast<std::size_t>(plant_->dof()) != params_.axis_count) {
    throw std::invalid_argument("sim bus '" + params_.name + "': plant has " + std::to_string(plant_->dof()) +
                                " joints but " + std::to_string(params_.axis_count) + " axes are configured");
  }
  if (params_.substeps < 1) throw std::invalid_argument("sim bus '" + params_.name + "': substeps must be >= 1");
  const auto n = static_cast<Eigen::Index>(params_.axis_count);
  tau_.setZero(n);
  q_.setZero(n);
  qd_.setZero(n);
}

SimBus::SimBus(const SimBusParams& params, std::unique_ptr<control::ContactPlant> plant, SimForceSensor sensor)
    : SimBus(params, std::unique_ptr<control::Plant>(plant.release())) {
  contact_ = static_cast<control::ContactPlant*>(plant_.get());
  force_sensor_ = std::move(sensor);
  if (force_sensor_.sensor && !force_sensor_.tool_in_sensor.matrix().allFinite()) {
    throw std::invalid_argument("sim bus '" + params_.name + "': the force sensor's tool frame is not finite");
  }
}

control::Wrench SimBus::true_sensor_wrench() const noexcept {
  const control::TaskPose& tool = contact_->tool_pose();
  Eigen::Isometry3d tool_pose = Eigen::Isometry3d::Identity();
  tool_pose.linear() = tool.rotation;
  tool_pose.translation() = tool.position_m;
  return control::wrench_in_frame(contact_->contact().force_n, tool.position_m,
                                  tool_pose * force_sensor_.tool_in_sensor.inverse());
}

void SimBus::tare_force_sensor(std::uint32_t samples) noexcept {
  if (force_sensor_.sensor) force_sensor_.sensor->tare(samples);
}

void SimBus::activate() {
  const auto n = static_cast<Eigen::Index>(params_.axis_count);
  for (Eigen::Index i = 0; i < n; ++i) q_[i] = params_.axes[i].initial_position_rad;
  qd_.setZero(n);
  plant_->reset(q_, qd_);
  if (force_sensor_.sensor) {
    force_sensor_.sensor->reset(true_sensor_wrench());
    if (force_sensor_.tare_samples > 0) force_sensor_.sensor->tare(force_sensor_.tare_samples);
  }
  for (std::size_t i = 0; i < params_.axis_count; ++i) {
    drives_[i] = cia402::DeviceStateMachine{};
    drives_[i].power_up_done();
    braked_[i] = true;
    brake_position_[i] = q_[static_cast<Eigen::Index>(i)];
    last_counts_rad_[i] = quantize(i, brake_position_[i]);
    applied_nm_[i] = 0.0;
  }
  started_ = false;
}

double SimBus::quantize(std::size_t axis, double position_rad) const noexcept {
  const double counts_per_rad = params_.axes[axis].encoder_counts_per_rev / (2.0 * std::numbers::pi);
  return std::floor(position_rad * counts_per_rad) / counts_per_rad;
}

void SimBus::advance_plant(double dt_s) noexcept {
  const auto n = static_cast<Eigen::Index>(params_.axis_count);
  const double h = dt_s / params_.substeps;
  for (int s = 0; s < params_.substeps; ++s) {
    for (Eigen::Index i = 0; i < n; ++i) tau_[i] = applied_nm_[i];
    plant_->step(h, tau_);
    // A braked axis is held where the brake closed: a brake with ample holding torque.
    bool any_braked = false;
    q_ = plant_->position();
    qd_ = plant_->velocity();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (braked_[i] || blocked_[i]) {
        q_[i] = brake_position_[i];
        qd_[i] = 0.0;
        any_braked = true;
      }
    }
    if (any_braked) plant_->reset(q_, qd_);
  }
}

BusStatus SimBus::receive(rt::Nanos t_k, ProcessImage& image, EventSink&) noexcept {
  if (started_ && t_k > last_t_) {
    // Cap the catch-up so a long stall cannot make one receive integrate for seconds.
    const rt::Nanos dt = std::min<rt::Nanos>(t_k - last_t_, 100 * params_.period_ns);
    advance_plant(rt::to_seconds(dt));
  }
  started_ = true;
  const rt::Nanos elapsed = t_k - last_t_;
  last_t_ = t_k;
  image.axis_count = params_.axis_count;
  const auto& q = plant_->position();
  for (std::size_t i = 0; i < params_.axis_count; ++i) {
    auto& drive = drives_[i];
    if (drive.state() == DriveState::kFaultReactionActive) drive.fault_reaction_done();
    if (drive.state() == DriveState::kQuickStopActive &&
        std::abs(plant_->velocity()[static_cast<Eigen::Index>(i)]) < params_.axes[i].quick_stop_done_velocity) {
      drive.quick_stop_done();
    }
    const double measured = quantize(i, q[static_cast<Eigen::Index>(i)] + encoder_offset_rad_[i]);
    AxisFeedback& fb = image.feedback[i];
    if (suppress_cycles_[i] > 0) {
      --suppress_cycles_[i];
      fb.fresh = false;  // the last sample stays in the image, as a missed TPDO leaves it
      continue;
    }
    fb.position_rad = measured;
    // The drive's 606Ch: a raw difference of encoder readings, as simple drives report it.
    fb.velocity_rad_s = elapsed > 0 ? (measured - last_counts_rad_[i]) / rt::to_seconds(elapsed) : 0.0;
    last_counts_rad_[i] = measured;
    fb.torque_nm = applied_nm_[i];
    fb.statusword = drive.statusword();
    fb.mode_display = held_[i].mode;
    fb.error_code = drive.state() == DriveState::kFault ? 0x5000 : 0;
    fb.sample_time_ns = t_k;
    fb.received_ns = t_k;
    fb.fresh = true;
    if (nan_cycles_[i] > 0) {
      --nan_cycles_[i];
      fb.position_rad = std::numeric_limits<double>::quiet_NaN();
      fb.velocity_rad_s = std::numeric_limits<double>::quiet_NaN();
    }
  }
  image.wrench.fresh = false;
  if (force_sensor_.sensor) {
    const control::ForceTorqueReading& r = force_sensor_.sensor->sample(true_sensor_wrench());
    for (int i = 0; i < 3; ++i) {
      image.wrench.force_n[static_cast<std::size_t>(i)] = r.wrench.force_n[i];
      image.wrench.torque_nm[static_cast<std::size_t>(i)] = r.wrench.torque_nm[i];
    }
    image.wrench.saturated = r.saturated;
    image.wrench.sample_time_ns = t_k;
    image.wrench.fresh = true;
  }
  return BusStatus::kOk;
}

BusStatus SimBus::transmit(rt::Nanos, const ProcessImage& image, EventSink&) noexcept {
  const auto& q = plant_->position();
  const auto& v = plant_->velocity();
  for (std::size_t i = 0; i < params_.axis_count; ++i) {
    const auto idx = static_cast<Eigen::Index>(i);
    const AxisCommand& cmd = image.command[i];
    const SimAxisParams& ax = params_.axes[i];
    auto& drive = drives_[i];
    drive.on_controlword(cmd.controlword);
    held_[i] = cmd;
    double torque = 0.0;
    switch (drive.state()) {
      case DriveState::kOperationEnabled:
        switch (cmd.mode) {
          case OperatingMode::kCyclicSyncTorque:
            torque = cmd.target_torque_nm;
            break;
          case OperatingMode::kCyclicSyncPosition:
            torque = ax.position_kp * (cmd.target_position_rad - q[idx]) + ax.velocity_kd * (cmd.target_velocity_rad_s - v[idx]) +
                     cmd.target_torque_nm;
            break;
          case OperatingMode::kCyclicSyncVelocity:
            torque = ax.velocity_kd * (cmd.target_velocity_rad_s - v[idx]) + cmd.target_torque_nm;
            break;
          case OperatingMode::kNone:
            break;
        }
        break;
      case DriveState::kQuickStopActive:
      case DriveState::kFaultReactionActive:
        torque = -ax.quick_stop_damping * v[idx];
        break;
      default:
        break;
    }
    if (!std::isfinite(torque)) torque = 0.0;  // a drive never applies a NaN
    applied_nm_[i] = std::fmax(-ax.rated_torque_nm, std::fmin(ax.rated_torque_nm, torque));
    const bool brake = !drive.power_stage_on();
    if (brake && !braked_[i]) brake_position_[i] = q[idx];
    braked_[i] = brake;
  }
  return BusStatus::kOk;
}

void SimBus::inject_drive_fault(std::size_t axis) noexcept {
  if (axis < params_.axis_count) drives_[axis].raise_fault();
}

}  // namespace motion::drivers

namespace motion::drivers {

void SimBus::set_blocked(std::size_t axis, bool blocked) noexcept {
  if (axis >= params_.axis_count) return;
  if (blocked && !blocked_[axis] && !braked_[axis]) brake_position_[axis] = plant_->position()[static_cast<Eigen::Index>(axis)];
  blocked_[axis] = blocked;
}

void SimBus::suppress_feedback(std::size_t axis, std::uint32_t cycles) noexcept {
  if (axis < params_.axis_count) suppress_cycles_[axis] = cycles;
}

void SimBus::inject_nan_feedback(std::size_t axis, std::uint32_t cycles) noexcept {
  if (axis < params_.axis_count) nan_cycles_[axis] = cycles;
}

void SimBus::add_encoder_offset(std::size_t axis, double offset_rad) noexcept {
  if (axis < params_.axis_count) encoder_offset_rad_[axis] += offset_rad;
}

}  // namespace motion::drivers
