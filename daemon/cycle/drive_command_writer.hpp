#pragma once

#include <array>
#include <cstdint>

#include "control/types.hpp"
#include "daemon/cycle/group_params.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/process_image.hpp"
#include "rt/capacities.hpp"

namespace motion::daemon {

/// What the group wants the drives to do this cycle.
struct DriveTargets {
  drivers::cia402::Goal goal = drivers::cia402::Goal::kDisabled;
  const control::JointReference* reference = nullptr;  ///< target position (CSP), velocity (CSV)
  const control::JointVector* torque_nm = nullptr;     ///< target torque (CST), the offset otherwise
  const control::JointVector* hold_rad = nullptr;      ///< where each axis is: the target if the reference is bad
};

/// Writes the group's command image: each axis's CiA 402 controlword one step towards the goal
/// (the fault-reset edge when one is asked for), its configured mode (6060h) and its targets.
/// The last guard before the bus: nothing non-finite ever reaches a drive. RT-safe.
class DriveCommandWriter {
 public:
  explicit DriveCommandWriter(const GroupParams& params) noexcept : params_(params) {}

  /// The next three cycles send the fault-reset edge (bit 7 low, high, low) to faulted drives.
  void request_fault_reset() noexcept { reset_cycles_ = 3; }
  /// A fault reset is still on the wire. RT-safe.
  bool resetting() const noexcept { return reset_cycles_ > 0; }

  void write(const DriveTargets& targets, const std::array<const drivers::AxisFeedback*, rt::kMaxAxes>& feedback,
             const std::array<drivers::AxisCommand*, rt::kMaxAxes>& command) noexcept;

 private:
  const GroupParams& params_;
  int reset_cycles_ = 0;
};

}  // namespace motion::daemon
