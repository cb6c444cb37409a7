#pragma once

// A stand-in for motiond's DDS side: a scripted axis group that runs a loop on its own thread at
// the configured period and drives MotiondDds (publish every cycle, events, stats; commands
// arrive through an SPSC queue). For motionctl's parsing and the DDS library's transport tests
// only: its command handling is a script, not motiond's rules (it takes gains under any law,
// for one); what a command means is tested against motiond itself (motiond_fixture.hpp).

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dds/motiond_dds.hpp"
#include "rt/spsc_queue.hpp"

namespace motion::dds::testing {

class FakeMotiond {
 public:
  struct Options {
    ParticipantConfig participant;
    TelemetryConfig telemetry;
    rt::Nanos period_ns = rt::kNanosPerMilli;
    std::vector<AxisLimits> axes{AxisLimits{"shoulder", -2.0, 2.0, 3.0, 10.0, 100.0},
                                 AxisLimits{"elbow", -1.5, 1.5, 3.0, 10.0, 100.0}};
  };

  explicit FakeMotiond(Options options);
  ~FakeMotiond();

  GroupState group_state() const noexcept { return state_.load(); }
  double position(std::size_t axis) const;
  AxisGains gains(std::size_t axis) const;
  std::string law() const;
  std::uint64_t commands_applied() const noexcept { return applied_.load(); }
  std::uint64_t cycles() const noexcept { return cycle_.load(); }
  std::uint64_t events_emitted() const noexcept { return event_sequence_.load(); }
  CommandCounters command_counters() const noexcept { return dds_->command_counters(); }
  int matched_command_writers() const { return dds_->commands().matched_writers(); }
  PublisherCounters publisher_counters() const noexcept { return dds_->publisher_counters(); }

  /// Latches a drive fault on `axis` in the next cycle (as a drive reporting Fault would).
  void inject_fault(int axis);
  /// Emits one warning event from the loop thread (to produce known event streams).
  void emit_warning();

 private:
  void run();
  void apply(const Command& c);
  void set_state(GroupState s);
  void emit(rt::Severity severity, rt::EventCode code, int axis, double value, double limit);
  void step();

  Options options_;
  std::unique_ptr<MotiondDds> dds_;
  rt::SpscQueue<Command, 16> commands_;
  std::atomic<GroupState> state_{GroupState::kDisabled};
  std::atomic<std::uint64_t> applied_{0};
  std::atomic<std::uint64_t> cycle_{0};
  std::atomic<std::uint64_t> event_sequence_{0};
  std::atomic<int> fault_request_{-1};
  std::atomic<int> warning_requests_{0};
  std::atomic<bool> stop_{false};

  // Loop thread state; read by tests under mutex_.
  mutable std::mutex mutex_;
  std::size_t n_;
  std::vector<double> q_, qd_, ref_, target_, jog_velocity_;
  std::vector<AxisGains> gains_;
  std::string law_ = "pid";
  double move_velocity_ = 1.0;
  int enable_countdown_ = 0;
  rt::Nanos jog_deadline_ = 0;
  rt::Nanos now_ = 0;
  rt::CycleStats stats_;
  std::thread thread_;
};


}  // namespace motion::dds::testing
