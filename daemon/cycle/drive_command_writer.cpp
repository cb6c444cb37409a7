#include "daemon/cycle/drive_command_writer.hpp"

#include <cmath>

namespace motion::daemon {

using drivers::cia402::DriveState;

void DriveCommandWriter::write(const DriveTargets& t,
                               const std::array<const drivers::AxisFeedback*, rt::kMaxAxes>& feedback,
                               const std::array<drivers::AxisCommand*, rt::kMaxAxes>& command) noexcept {
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const auto a = static_cast<std::size_t>(i);
    drivers::AxisCommand& cmd = *command[a];
    const DriveState ds = drivers::cia402::decode_state(feedback[a]->statusword);
    std::uint16_t cw = drivers::cia402::next_controlword(ds, t.goal);
    if (reset_cycles_ > 0 && ds == DriveState::kFault) {
      cw = reset_cycles_ == 2 ? drivers::cia402::controlword::kFaultReset : drivers::cia402::controlword::kDisableVoltage;
    }
    cmd.controlword = cw;
    cmd.mode = params_.modes[a];
    // A bad torque becomes zero, a bad target the measured position (hold).
    const double hold = std::isfinite((*t.hold_rad)[i]) ? (*t.hold_rad)[i] : 0.0;
    const double tau = (*t.torque_nm)[i];
    const double q_ref = t.reference->position[i];
    const double v_ref = t.reference->velocity[i];
    cmd.target_torque_nm = std::isfinite(tau) ? tau : 0.0;  // applied only in Operation Enabled
    cmd.target_position_rad = std::isfinite(q_ref) ? q_ref : hold;
    cmd.target_velocity_rad_s = std::isfinite(v_ref) ? v_ref : 0.0;
  }
  if (reset_cycles_ > 0) --reset_cycles_;
}

}  // namespace motion::daemon
