#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "daemon/motion_cycle.hpp"
#include "daemon/overrun_tally.hpp"
#include "rt/cycle_loop.hpp"

namespace motion::daemon {

/// Names for what the RT side reports by index.
struct Naming {
  std::vector<std::string> groups;
  std::vector<std::vector<std::string>> group_axes;
  std::vector<std::string> buses;
  std::vector<std::vector<std::string>> bus_axes;
  /// "group arm axis elbow", "bus sim0", "loop" ...
  std::string describe(const rt::Event& e) const;
};

/// The non-RT side of the loop: drains the event and sample rings, logs events and a periodic
/// status line, keeps the latest sample of each group. Runs on the main thread; never blocks
/// the RT thread (the rings drop when it falls behind, and the drops are counted). Overrun
/// warnings are logged as one summary line per status interval (every second when status
/// lines are off) and when the loop ends; every other event gets its own line.
class Supervisor {
 public:
  Supervisor(rt::CycleLoop& loop, MotionCycle& cycle, Naming naming, double status_interval_s);

  /// Drains what is waiting and logs; call every few milliseconds.
  void poll();

  /// Optional consumers (telemetry); called on the supervisor's thread.
  std::function<void(const rt::Event&)> on_event;
  std::function<void(const CycleSample&)> on_sample;
  /// Called for every fault before it is logged; what it returns is appended to the log line
  /// (the flight recorder's file).
  std::function<std::string(const rt::Event&)> on_fault;

  /// SIGHUP: a new status interval, from the next line on.
  void set_status_interval(double seconds);

  std::uint64_t faults_logged() const noexcept { return faults_; }
  std::uint64_t samples_received() const noexcept { return samples_; }
  const rt::StatsSummary& latest_stats() const noexcept { return stats_; }

 private:
  void log_event(const rt::Event& e, const std::string& note) const;
  void log_status();
  void log_overruns();

  rt::CycleLoop& loop_;
  MotionCycle& cycle_;
  Naming naming_;
  rt::Nanos status_interval_ns_;
  rt::Nanos next_status_ = 0;
  std::uint64_t faults_ = 0;
  std::uint64_t samples_ = 0;
  rt::StatsSummary stats_;
  std::vector<CycleSample> latest_;
  double max_error_since_status_ = 0.0;
  OverrunTally overruns_;
  rt::Nanos next_overrun_line_ = 0;  // only when status lines are off
};

}  // namespace motion::daemon
