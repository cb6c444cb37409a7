#include "drivers/sim/compliant_cell_bus.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motion::drivers {

using cia402::DriveState;

namespace {

control::CompliantRobotParams at_period(control::CompliantRobotParams robot, rt::Nanos period_ns) {
  robot.servo.interface_period_s = rt::to_seconds(period_ns);
  return robot;
}

}  // namespace

CompliantCellBus::CompliantCellBus(const CompliantCellBusParams& params) : params_(params) {
  if (params_.period_ns <= 0) throw std::invalid_argument("compliant cell bus '" + params_.name + "': period must be > 0");
  params_.robot = at_period(params_.robot, params_.period_ns);
  if (params_.plane) plane_ = std::make_unique<control::ContactPlane>(*params_.plane);
  params_.robot.sensor.seed = params_.seed;
  robot_ = std::make_unique<control::CompliantRobot>(params_.robot, plane_.get());
}

void CompliantCellBus::activate() {
  robot_->reset(params_.initial_position_m, params_.seed);
  // Tared at rest in free space, as an operator zeroes the sensor before work.
  if (params_.tare_samples > 0) {
    control::Vec6 sum = control::Vec6::Zero();
    for (std::uint32_t k = 0; k < params_.tare_samples; ++k) sum += robot_->read().displacement;
    robot_->sensor().tare(sum / static_cast<double>(params_.tare_samples));
  }
  reading_ = robot_->read();
  command_ = params_.initial_position_m;
  last_position_ = reading_.arm_m - robot_->tcp_offset();
  for (std::size_t i = 0; i < 3; ++i) {
    drives_[i] = cia402::DeviceStateMachine{};
    drives_[i].power_up_done();
    enabled_[i] = false;
    mode_[i] = OperatingMode::kCyclicSyncPosition;
  }
  started_ = false;
}

BusStatus CompliantCellBus::receive(rt::Nanos t_k, ProcessImage& image, EventSink&) noexcept {
  if (started_ && t_k > last_t_) {
    // Whole interface periods; a stall is caught up for at most 100 of them.
    const rt::Nanos periods = std::clamp<rt::Nanos>((t_k - last_t_ + params_.period_ns / 2) / params_.period_ns, 1, 100);
    for (rt::Nanos p = 0; p < periods; ++p) robot_->cycle(command_);
  }
  const rt::Nanos elapsed = started_ ? t_k - last_t_ : 0;
  started_ = true;
  last_t_ = t_k;
  reading_ = robot_->read();
  const control::Vec3 position = reading_.arm_m - robot_->tcp_offset();  // the servo's encoders
  image.axis_count = 3;
  for (std::size_t i = 0; i < 3; ++i) {
    auto& drive = drives_[i];
    // A position-controlled drive's reactions end at once: its servo holds the axis.
    if (drive.state() == DriveState::kFaultReactionActive) drive.fault_reaction_done();
    if (drive.state() == DriveState::kQuickStopActive) drive.quick_stop_done();
    const auto a = static_cast<Eigen::Index>(i);
    AxisFeedback& fb = image.feedback[i];
    fb.position_rad = position[a];
    fb.velocity_rad_s = elapsed > 0 ? (position[a] - last_position_[a]) / rt::to_seconds(elapsed) : 0.0;
    fb.torque_nm = 0.0;
    fb.statusword = drive.statusword();
    fb.mode_display = mode_[i];
    fb.error_code = drive.state() == DriveState::kFault ? 0x5000 : 0;
    fb.sample_time_ns = t_k;
    fb.received_ns = t_k;
    fb.fresh = true;
  }
  last_position_ = position;
  for (std::size_t k = 0; k < 6; ++k) image.displacement.s[k] = reading_.displacement[static_cast<Eigen::Index>(k)];
  image.displacement.sample_time_ns = t_k;
  image.displacement.fresh = true;
  image.wrench.fresh = false;
  return BusStatus::kOk;
}

BusStatus CompliantCellBus::transmit(rt::Nanos, const ProcessImage& image, EventSink&) noexcept {
  for (std::size_t i = 0; i < 3; ++i) {
    const AxisCommand& cmd = image.command[i];
    auto& drive = drives_[i];
    drive.on_controlword(cmd.controlword);
    mode_[i] = cmd.mode;
    const auto a = static_cast<Eigen::Index>(i);
    const bool enabled = drive.state() == DriveState::kOperationEnabled && cmd.mode == OperatingMode::kCyclicSyncPosition;
    // Leaving Operation Enabled, the servo holds where the axis is; a non-finite target is not taken.
    if (enabled && std::isfinite(cmd.target_position_rad)) command_[a] = cmd.target_position_rad;
    if (!enabled && enabled_[i]) command_[a] = last_position_[a];
    enabled_[i] = enabled;
  }
  return BusStatus::kOk;
}

}  // namespace motion::drivers
