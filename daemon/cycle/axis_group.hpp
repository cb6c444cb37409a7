#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "control/laws/controller.hpp"
#include "control/models/dynamics_model.hpp"
#include "control/trajectory/planned_motion.hpp"
#include "daemon/cycle/cycle_sample.hpp"
#include "daemon/cycle/group_command.hpp"
#include "daemon/assembly/law_factory.hpp"
#include "drivers/bus.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "rt/cycle_loop.hpp"

namespace motion::daemon {

struct AxisLimits {
  double position_min_rad = -1e9;
  double position_max_rad = 1e9;
  double velocity_rad_s = 1.0;
  double acceleration_rad_s2 = 1.0;  ///< also the quick-stop deceleration
  double jerk_rad_s3 = 10.0;
  double torque_nm = 1.0;
  double following_error_rad = 0.1;            ///< base of the following-error limit
  double following_error_velocity_gain_s = 0.0; ///< limit = base + k·|v_ref| (s)
  double velocity_fault_rad_s = 1e9;            ///< |v| above this → axis fault
};

inline constexpr std::size_t kMaxWaypoints = 16;

/// The demonstration program: move through waypoints with a dwell at each, optionally forever.
struct ProgramParams {
  bool enabled = false;
  bool auto_enable = false;
  bool repeat = false;
  std::size_t waypoint_count = 0;
  std::array<std::array<double, drivers::kMaxAxes>, kMaxWaypoints> waypoints{};
  double move_time_s = 1.0;
  double dwell_s = 0.0;
};

/// Everything a group needs in the cycle, fixed before activation.
struct GroupParams {
  std::string name;  ///< for logs only, never read in the cycle
  std::uint8_t index = 0;
  Eigen::Index dof = 0;
  std::array<AxisLimits, drivers::kMaxAxes> limits{};
  /// CST: the law's torque goes to the drive. CSP/CSV: the drive closes its own loop on the
  /// reference position/velocity (the law still runs, for the following-error view, unused).
  std::array<drivers::OperatingMode, drivers::kMaxAxes> modes{
      drivers::OperatingMode::kCyclicSyncTorque, drivers::OperatingMode::kCyclicSyncTorque,
      drivers::OperatingMode::kCyclicSyncTorque, drivers::OperatingMode::kCyclicSyncTorque,
      drivers::OperatingMode::kCyclicSyncTorque, drivers::OperatingMode::kCyclicSyncTorque,
      drivers::OperatingMode::kCyclicSyncTorque, drivers::OperatingMode::kCyclicSyncTorque};
  double velocity_filter_hz = 150.0;
  rt::Nanos enable_timeout_ns = rt::kNanosPerSecond;
  std::uint32_t stale_limit_cycles = 3;      ///< feedback not fresh this many cycles → fault
  double shutdown_torque_ramp_s = 0.1;       ///< clean exit: torque ramps to zero over this
  rt::Nanos disable_timeout_ns = 200 * rt::kNanosPerMilli;
  ProgramParams program;
};

/// One axis group inside the cycle: its CiA 402 sequencing, safety checks, trajectory,
/// control law and limits. Owned by the RT thread after activation; every method below that is
/// called from the cycle is RT-safe.
class AxisGroup {
 public:
  /// `law` comes with what it borrows (its model, its regressor); the group keeps them alive.
  AxisGroup(const GroupParams& params, LawBundle law);
  /// Prepares another law that set-law may switch to while disabled (index 1, 2, … in the order
  /// added; the constructor's is 0). Set-up only.
  void add_law(LawBundle law);
  std::size_t law_count() const noexcept { return laws_.size(); }
  std::size_t active_law() const noexcept { return active_law_; }

  /// Wires group axis `i` to its slots in a bus's process image. Set-up only.
  void bind(std::size_t i, const drivers::AxisFeedback* feedback, drivers::AxisCommand* command);

  /// Applies a command from the command ring in the cycle of nominal time `t_k`. RT-safe.
  void apply(const GroupCommand& command, rt::Nanos t_k, rt::EventSink& events) noexcept;

  /// One cycle, after the buses' receive and before their transmit. `bus_fault` is true when
  /// any bus this group uses reported a fault this cycle. RT-safe.
  void cycle(const rt::CycleTiming& timing, bool bus_fault, rt::EventSink& events) noexcept;

  /// Starts a group stop for a fault found outside the group (overrun limit). RT-safe.
  void fault_stop(rt::EventCode code, int axis, double value, double limit, rt::EventSink& events) noexcept;

  void fill_sample(const rt::CycleTiming& timing, CycleSample& sample) const noexcept;

  GroupState state() const noexcept { return state_; }
  bool finished() const noexcept { return state_ == GroupState::kFinished; }
  const GroupParams& params() const noexcept { return params_; }

  /// RMS of (reference − position) over the enabled cycles, per axis (rad). Read after the run.
  double rms_error(std::size_t axis) const noexcept;
  /// Largest |reference − position| seen while tracking (rad), any axis.
  double max_following_error() const noexcept { return max_following_error_; }

 private:
  void set_state(GroupState next, rt::EventSink& events) noexcept;
  void start_stop(GroupState after, rt::EventSink& events) noexcept;
  void read_feedback() noexcept;
  bool check_safety(const rt::CycleTiming& timing, bool bus_fault, rt::EventSink& events) noexcept;
  void update_reference(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;
  control::PlanStatus plan_move(rt::Nanos start, const std::array<double, drivers::kMaxAxes>& target, double duration_s,
                                control::MotionShape shape, const control::JointLimits& limits) noexcept;
  void start_trajectory(const GroupCommand& c, rt::EventSink& events) noexcept;
  void set_law(const GroupCommand& c, rt::EventSink& events) noexcept;
  void reject(const GroupCommand& c, double why, rt::EventSink& events) noexcept;
  void step_program(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;
  bool ramp_to_standstill(double dt_s) noexcept;
  void step_jog(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;
  void set_gains(const GroupCommand& command, rt::EventSink& events) noexcept;
  void compute_torque(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;
  void write_commands(const rt::CycleTiming& timing) noexcept;
  bool all_axes_in(drivers::cia402::DriveState s) const noexcept;

  GroupParams params_;
  std::vector<LawBundle> laws_;
  std::size_t active_law_ = 0;
  control::Controller* law_;
  std::array<const drivers::AxisFeedback*, drivers::kMaxAxes> feedback_{};
  std::array<drivers::AxisCommand*, drivers::kMaxAxes> command_{};

  GroupState state_ = GroupState::kDisabled;
  GroupState after_stop_ = GroupState::kDisabled;  ///< where a stop ramp ends
  rt::Nanos state_since_ = 0;
  rt::Nanos now_ = 0;
  bool pending_enable_ = false;
  /// The fault came from the feedback itself (NaN, stale, a jump beyond a limit), or the law lost
  /// the axis during the stop ramp: the law cannot be trusted to stop it, so the drives do
  /// (CiA 402 quick stop, controlword 0x0002) while the reference ramps down.
  bool drive_side_stop_ = false;
  int fault_reset_cycles_ = 0;
  double torque_scale_ = 1.0;
  bool moving_ = false;
  bool pending_move_ = false;
  std::array<double, drivers::kMaxAxes> pending_target_{};
  double pending_duration_s_ = 0.0;
  control::MotionShape pending_shape_ = control::MotionShape::kQuintic;
  control::JointLimits pending_limits_;
  bool jogging_ = false;
  bool jog_expired_ = false;
  rt::Nanos jog_deadline_ = 0;
  std::array<double, drivers::kMaxAxes> jog_velocity_{};
  bool dwelling_ = false;
  std::size_t next_waypoint_ = 0;
  rt::Nanos segment_start_ = 0;
  rt::Nanos dwell_end_ = 0;

  control::PlannedMotion motion_;
  control::JointLimits axis_limits_;  ///< each axis's own v, a, j
  control::JointReference reference_;
  control::JointState state_estimate_;
  control::JointVector previous_position_;  ///< each axis's last fresh sample and its stamp
  std::array<rt::Nanos, drivers::kMaxAxes> previous_stamp_{};
  std::array<bool, drivers::kMaxAxes> have_previous_{};
  control::JointVector tau_;
  control::JointVector torque_limit_;

  std::array<std::uint32_t, drivers::kMaxAxes> stale_cycles_{};
  std::array<bool, drivers::kMaxAxes> drive_faulted_{};
  std::array<bool, drivers::kMaxAxes> saturated_{};  ///< torque at its limit last cycle (warn on the edge)
  std::array<double, drivers::kMaxAxes> error_sq_sum_{};
  std::uint64_t tracked_cycles_ = 0;
  double max_following_error_ = 0.0;
};

}  // namespace motion::daemon
