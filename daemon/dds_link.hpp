#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "config/config.hpp"
#include "daemon/cycle_sample.hpp"
#include "daemon/motion_cycle.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/event.hpp"

namespace motion::dds {
class MotiondDds;
struct StatsReport;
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
  std::string law_;
  std::unique_ptr<dds::StatsReport> report_;  // large (histograms): allocated once
  std::unique_ptr<dds::MotiondDds> dds_;
  GroupState last_state_ = GroupState::kDisabled;
  bool moving_ = false;
  std::uint64_t commands_dropped_ = 0;
};

}  // namespace motion::daemon
