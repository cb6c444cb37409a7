#pragma once

#include <memory>
#include <string>

#include "config/config.hpp"
#include "daemon/service/fault_dump.hpp"
#include "daemon/cycle/flight_recorder.hpp"
#include "daemon/cycle/motion_cycle.hpp"
#include "daemon/service/sd_notify.hpp"
#include "daemon/service/supervisor.hpp"
#include "daemon/service/watchdog.hpp"
#include "rt/cycle_loop.hpp"

namespace motion::daemon {

/// motiond as a service, on the non-RT supervisor thread: systemd readiness (READY=1 after
/// rt.ready_after_cycles clean cycles), the watchdog (fed only while the RT counter moves),
/// STATUS lines, SIGHUP reloads of the safe settings, e-stop inputs (SIGUSR1 and
/// estop.input_file) and flight-recorder dumps on faults. Not RT-safe; never blocks the loop.
class ServiceLink {
 public:
  /// Hooks itself into `supervisor` (fault events name their dump file) and `cycle` (recorder).
  ServiceLink(const config::Config& config, rt::CycleLoop& loop, MotionCycle& cycle, Supervisor& supervisor);

  /// Call on every supervisor tick, after Supervisor::poll.
  void tick();
  /// SIGHUP: reload; SIGUSR1: e-stop. Other signals are not for it.
  void on_signal(int sig);
  /// The loop has ended: final dump, STOPPING=1.
  void finish();

  bool ready_sent() const noexcept { return ready_sent_; }
  std::uint64_t estops() const noexcept { return estops_; }
  const FaultDumper& dumper() const noexcept { return *dumper_; }

 private:
  void estop(const char* why);
  void reload();
  std::string status_line() const;

  config::Config config_;
  rt::CycleLoop& loop_;
  MotionCycle& cycle_;
  Supervisor& supervisor_;
  SdNotifier notifier_;
  WatchdogFeeder feeder_;
  std::unique_ptr<FlightRecorder> recorder_;
  std::unique_ptr<FaultDumper> dumper_;
  rt::Nanos status_period_ns_;
  rt::Nanos next_status_ = 0;
  bool ready_sent_ = false;
  bool estop_file_present_ = false;
  std::uint64_t estops_ = 0;
};

}  // namespace motion::daemon
