#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "control/kinematics/kinematics.hpp"
#include "control/trajectory/planned_motion.hpp"
#include "daemon/cycle/cycle_sample.hpp"
#include "daemon/cycle/law_bundle.hpp"
#include "daemon/cycle/motion_cycle.hpp"
#include "daemon/service/identification_run.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/event.hpp"

namespace motion::dds {
class MotiondDds;
struct Command;
struct StatsReport;
enum class RejectReason : std::uint8_t;
}  // namespace motion::dds

namespace motion::daemon {

/// motiond's DDS side wired to the cycle: telemetry from the supervisor's drained rings
/// (state, events, stats, rt/joint_states) and commands validated by the command server, then
/// translated to GroupCommands for the remote command ring. Non-RT throughout; the RT thread
/// never waits on any of it (full rings drop and count).
class DdsLink {
 public:
  /// Throws std::runtime_error when Fast DDS refuses the setup (e.g. unreadable security files).
  DdsLink(const config::Config& config, rt::CycleLoop& loop, MotionCycle& cycle);
  ~DdsLink();
  DdsLink(const DdsLink&) = delete;
  DdsLink& operator=(const DdsLink&) = delete;

  /// The supervisor's consumers; call on the supervisor's thread.
  void on_sample(const CycleSample& sample);
  void on_event(const rt::Event& event);
  /// Publishes motiond/stats when due; call every supervisor tick.
  void tick();

 private:
  rt::CycleLoop& loop_;
  MotionCycle& cycle_;
  std::string config_hash_;
  std::vector<config::LawKind> laws_;  ///< the group's prepared laws; samples name the active one
  std::uint8_t law_index_ = 0;
  /// Whether a trajectory can be followed from the group's latest reference: answered to the
  /// client before the command is queued (the cycle checks again, from where it then is).
  std::string check_motion(dds::Command& command);
  /// Whether the law in use takes the command (set-gains sets PID gains): answered to the client
  /// instead of a reply "accepted" for a command the cycle would then refuse.
  std::string check_state(const dds::Command& command);
  /// The impedance law's own rules on an impedance or force command, on the command thread's
  /// instance of the law (impedance_checker_), at the group's last measured position.
  std::string check_impedance(const dds::Command& command);
  std::unique_ptr<LawBundle> impedance_checker_;  ///< null when the group does not prepare the impedance
  std::vector<double> impedance_inertia_;         ///< M_d per task axis, for the refusal's figures
  control::JointVector last_position_;            ///< measured, under reference_mutex_
  std::size_t axis_count_ = 0;
  control::JointLimits axis_limits_;
  std::mutex reference_mutex_;  // on_sample (supervisor thread) vs. check_motion/check_state (command thread)
  std::uint8_t checked_law_index_ = 0;  ///< law_index_ for the command thread, under reference_mutex_
  control::JointVector last_reference_;
  bool have_reference_ = false;
  std::unique_ptr<control::PlannedMotion> scratch_;  ///< large: allocated once
  /// The group's robot kinematics for the command thread's Cartesian checks (the cycle has its
  /// own instance); null when the robot has none, and then why.
  std::unique_ptr<control::Kinematics> kinematics_;
  std::string no_kinematics_;
  std::vector<std::string> axis_names_;
  std::unique_ptr<dds::StatsReport> report_;  // large (histograms): allocated once
  std::unique_ptr<dds::MotiondDds> dds_;
  GroupState last_state_ = GroupState::kDisabled;
  bool moving_ = false;
  std::uint64_t commands_dropped_ = 0;
  /// The remote command ring has two producers, the command thread and the identification's
  /// worker: each push holds this (the cycle's pop side takes no lock).
  std::mutex push_mutex_;
  bool push(const GroupCommand& c);
  /// `motionctl identify`: null when the group's model cannot be identified (why in no_identification_).
  std::unique_ptr<IdentificationRun> identification_;
  std::string no_identification_;
  std::uint64_t identification_published_ = 0;  ///< its changes() last published
  std::string check_identify(const dds::Command& command, dds::RejectReason& reason);
};

}  // namespace motion::daemon
