#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "control/estimation/filtered_difference.hpp"
#include "control/kinematics/kinematics.hpp"
#include "daemon/cycle/cartesian_path.hpp"
#include "control/laws/controller.hpp"
#include "daemon/cycle/cycle_sample.hpp"
#include "daemon/cycle/drive_command_writer.hpp"
#include "daemon/cycle/group_command.hpp"
#include "daemon/cycle/group_params.hpp"
#include "daemon/cycle/law_bundle.hpp"
#include "daemon/cycle/reference_generator.hpp"
#include "daemon/cycle/safety_monitor.hpp"
#include "drivers/process_image.hpp"
#include "rt/capacities.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/event_sink.hpp"

namespace motion::daemon {

/// One axis group inside the cycle: the group's state machine (disabled → enabling → enabled →
/// stopping → fault / shutdown → finished) over its parts, each with one job:
///   - the velocity estimate (control::FilteredDifference on the drives' own sample stamps),
///   - the SafetyMonitor (what is a fault, and how the group answers it),
///   - the ReferenceGenerator (program, moves, trajectories, jogs and stop ramps, one MotionSource
///     at a time),
///   - the control law (one of the prepared LawBundles) and the torque limits,
///   - the DriveCommandWriter (controlword, mode and targets into the command image).
/// Owned by the RT thread after activation; every method called from the cycle is RT-safe.
class AxisGroup {
 public:
  /// `law` comes with what it borrows (its model, its regressor); the group keeps them alive.
  /// Throws std::invalid_argument for a law of another size or a bad velocity filter.
  AxisGroup(const GroupParams& params, LawBundle law);
  AxisGroup(const AxisGroup&) = delete;
  AxisGroup& operator=(const AxisGroup&) = delete;

  /// Prepares another law that set-law may switch to while disabled (index 1, 2, … in the order
  /// added; the constructor's is 0). Set-up only.
  void add_law(LawBundle law);
  std::size_t law_count() const noexcept { return laws_.size(); }
  std::size_t active_law() const noexcept { return active_law_; }

  /// The robot's kinematics: the tool point in every sample, Cartesian moves, and the program's
  /// circle, which is walked here (throws std::runtime_error with the reason when refused; the
  /// config check refuses it at load already). Set-up only, once.
  void set_kinematics(std::unique_ptr<control::Kinematics> kinematics);
  bool has_kinematics() const noexcept { return kinematics_ != nullptr; }

  /// Wires group axis `i` to its slots in a bus's process image. Set-up only.
  void bind(std::size_t i, const drivers::AxisFeedback* feedback, drivers::AxisCommand* command);
  /// The force/torque sensor in the group's bus image (sensor axes, about its origin, which is
  /// the tool point): the impedance law gets its reading every cycle. Set-up only.
  void bind_wrench(const drivers::WrenchFeedback* wrench) noexcept { wrench_ = wrench; }
  /// The compliant sensor in the group's bus image: the compliant force law gets its
  /// displacement every cycle. Set-up only.
  void bind_displacement(const drivers::DisplacementFeedback* displacement) noexcept { displacement_ = displacement; }
  /// The prepared law `index` when it is the compliant force law, else null (for tests and
  /// telemetry; the cycle owns it).
  const control::CompliantForceLaw* compliant_law(std::size_t index) const noexcept {
    return index < laws_.size() ? laws_[index].compliant : nullptr;
  }

  /// Applies a command from the command ring in the cycle of nominal time `t_k`. RT-safe.
  void apply(const GroupCommand& command, rt::Nanos t_k, rt::EventSink& events) noexcept;

  /// One cycle, after the buses' receive and before their transmit. `bus_fault` is true when
  /// any bus this group uses reported a fault this cycle. RT-safe.
  void cycle(const rt::CycleTiming& timing, bool bus_fault, rt::EventSink& events) noexcept;

  void fill_sample(const rt::CycleTiming& timing, CycleSample& sample) const noexcept;

  GroupState state() const noexcept { return state_; }
  MotionSource source() const noexcept { return reference_.source(); }
  bool finished() const noexcept { return state_ == GroupState::kFinished; }
  const GroupParams& params() const noexcept { return params_; }

  /// RMS of (reference − position) over the enabled cycles, per axis (rad), the reference being
  /// the one the law tracks (tracked_reference()). Read after the run.
  double rms_error(std::size_t axis) const noexcept;
  /// Largest |tracked reference − position| seen while tracking (rad), any axis.
  double max_following_error() const noexcept { return max_following_error_; }

 private:
  void set_state(GroupState next, rt::EventSink& events) noexcept;
  void start_stop(GroupState after, rt::EventSink& events) noexcept;
  void fault_stop(const FaultFinding& fault, rt::EventSink& events) noexcept;
  void act_on(const SafetyReport& report, rt::EventSink& events) noexcept;
  void read_feedback() noexcept;
  void sequence(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;
  void update_reference(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;
  void compute_torque(const rt::CycleTiming& timing, rt::EventSink& events) noexcept;
  drivers::cia402::Goal drive_goal() const noexcept;
  void motion_command(const GroupCommand& c, rt::EventSink& events) noexcept;
  void set_law(const GroupCommand& c, rt::EventSink& events) noexcept;
  void set_gains(const GroupCommand& c, rt::EventSink& events) noexcept;
  void impedance_command(const GroupCommand& c, rt::EventSink& events) noexcept;
  void compliant_command(control::CompliantForceLaw& law, const GroupCommand& c, rt::EventSink& events) noexcept;
  /// What the drives' position targets are this cycle: a position law's command while it
  /// controls, else the reference.
  const control::JointReference& position_target() const noexcept;
  /// What the axes track: a preview law's delayed reference while it controls, else the reference.
  const control::JointReference& tracked_reference() const noexcept;
  /// A preview law's delayed path has come to rest too (true for every other law).
  bool law_at_rest() const noexcept;
  void feed_law() noexcept;
  void fill_tool_sample(CycleSample& s) const noexcept;
  void reject(const GroupCommand& c, double why, rt::EventSink& events) noexcept;
  bool all_feedback_fresh() const noexcept;
  bool all_axes_in(drivers::cia402::DriveState s) const noexcept;
  GroupSituation situation() const noexcept;

  const GroupParams params_;
  std::vector<LawBundle> laws_;
  std::size_t active_law_ = 0;
  control::Controller* law_ = nullptr;
  std::array<const drivers::AxisFeedback*, rt::kMaxAxes> feedback_{};
  std::array<drivers::AxisCommand*, rt::kMaxAxes> command_{};

  SafetyMonitor safety_;
  SafetyReport report_;
  ReferenceGenerator reference_;
  DriveCommandWriter writer_;
  control::FilteredDifference velocity_;
  control::JointState state_estimate_;
  std::array<rt::Nanos, rt::kMaxAxes> previous_stamp_{};  ///< each axis's last fresh sample's DC stamp

  GroupState state_ = GroupState::kDisabled;
  GroupState after_stop_ = GroupState::kDisabled;  ///< where a stop ramp ends
  rt::Nanos state_since_ = 0;
  rt::Nanos now_ = 0;
  bool pending_enable_ = false;
  /// The drives quick-stop on their own while the reference ramps (FaultReaction::kDriveStop).
  bool drive_side_stop_ = false;
  double torque_scale_ = 1.0;

  std::unique_ptr<control::Kinematics> kinematics_;
  std::unique_ptr<CartesianPath> cartesian_;
  control::TaskPose tcp_;
  bool tcp_valid_ = false;
  const drivers::WrenchFeedback* wrench_ = nullptr;
  control::TaskVector measured_wrench_;  ///< what the impedance law got last (base axes, about the tool point)
  const drivers::DisplacementFeedback* displacement_ = nullptr;
  bool controlling_ = false;  ///< the law ran this cycle
  bool stop_ramp_done_ = false;  ///< the stop's reference is at rest; the law's may still move

  control::JointVector tau_;
  control::JointVector torque_limit_;
  std::array<bool, rt::kMaxAxes> saturated_{};  ///< torque at its limit last cycle (warn on the edge)
  std::array<double, rt::kMaxAxes> error_sq_sum_{};
  std::uint64_t tracked_cycles_ = 0;
  double max_following_error_ = 0.0;
};

}  // namespace motion::daemon
