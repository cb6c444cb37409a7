#include "daemon/service/runtime.hpp"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <ctime>
#include <fstream>
#include <future>
#include <memory>
#include <thread>

#include <spdlog/spdlog.h>

#include "config/hash.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/cycle/stall_hook.hpp"
#include "daemon/service/dds_link.hpp"
#include "daemon/service/naming.hpp"
#include "daemon/service/rt_self_check.hpp"
#include "daemon/service/service_link.hpp"
#include "daemon/service/summary.hpp"
#include "daemon/service/supervisor.hpp"
#include "rt/clock.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/rt_setup.hpp"
#include "rt/steered_clock.hpp"

namespace motion::daemon {
namespace {

void log_report(const rt::RtReport& report) {
  for (const auto& step : report.steps) {
    if (step.ok) spdlog::info("rt: {}: {}", step.name, step.detail);
    else spdlog::warn("rt: {} refused: {}", step.name, step.detail);
  }
}

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);   // reload the safe settings (ServiceLink)
  sigaddset(&set, SIGUSR1);  // e-stop (ServiceLink)
  return set;
}

RunSummary collect(const config::Config& config, const rt::CycleLoop& loop, MotionCycle& cycle, const Supervisor& sup) {
  RunSummary s;
  s.period_ns = loop.config().period_ns;
  s.stats = rt::summarize(loop.stats());
  for (std::size_t g = 0; g < cycle.group_count(); ++g) {
    const auto names = group_axis_names(config, g);
    for (std::size_t i = 0; i < names.size(); ++i) {
      s.axes.push_back({names[i], config.groups[g].name, cycle.group(g).rms_error(i)});
    }
    s.max_following_error_rad = std::max(s.max_following_error_rad, cycle.group(g).max_following_error());
  }
  // The loop has stopped: the buses' own figures are read directly, to the last cycle.
  for (std::size_t i = 0; i < cycle.bus_count() && i < config.buses.size(); ++i) {
    BusSummary& b = s.buses.emplace_back();
    b.name = config.buses[i].name;
    b.backend = config::word_of(config.buses[i].backend);
    cycle.bus(i).fill_diagnostics(b.figures);
  }
  s.samples_dropped = cycle.samples().dropped();
  s.events_dropped = cycle.events().dropped();
  s.faults = sup.faults_logged();
  return s;
}


}  // namespace

int run_daemon(const config::Config& config, const RunOptions& options) {
  // Block the stop signals in every thread; the main thread takes them with sigtimedwait.
  const sigset_t signals = stop_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  spdlog::info("config hash {}", config::config_hash(config));
  const rt::RtSettings settings = rt_settings(config);
  const rt::RtReport process_report = rt::prepare_process(settings);
  log_report(process_report);
  if (config.rt.enforce && !process_report.all_ok()) {
    spdlog::critical("rt.enforce is on and RT set-up failed: {}", process_report.failures());
    return 1;
  }

  // An EtherCAT bus steers the loop's clock to its segment's reference clock (DC): the loop
  // sleeps on that clock, so t_k stays on the slaves' SYNC0 however the crystals drift.
  const bool ethercat = std::any_of(config.buses.begin(), config.buses.end(),
                                    [](const config::BusConfig& b) { return b.backend == config::BackendKind::kEthercat; });
  auto steered = std::make_unique<rt::SteeredClock>();
  Transports transports;
  if (ethercat) transports.ethercat_time_base = steered.get();
  std::unique_ptr<MotionCycle> cycle;
  try {
    cycle = build_motion_cycle(config, transports);
    cycle->activate();
  } catch (const std::exception& e) {
    spdlog::critical("start-up failed: {}", e.what());
    return 1;
  }

  std::unique_ptr<rt::Clock> clock;
  switch (config.clock) {
    case config::ClockKind::kSim: clock = std::make_unique<rt::SimClock>(); break;
    case config::ClockKind::kReal:
      if (!ethercat) clock = std::make_unique<rt::MonotonicClock>();
      break;
  }
  rt::Clock& loop_clock = clock ? *clock : *steered;
  StallHook stall(*cycle, static_cast<std::uint64_t>(config.rt.test_stall_after_cycles));
  const bool stall_hook = config.rt.test_stall_after_cycles > 0;
  if (stall_hook) spdlog::warn("TEST HOOK rt.test_stall_after_cycles: the loop stalls after {} cycles", config.rt.test_stall_after_cycles);
  rt::CycleLoop loop(loop_clock, loop_config(config, options.duration_s), stall_hook ? static_cast<rt::CycleTask&>(stall) : *cycle);
  cycle->set_diagnostics_every(loop.config().full_stats_every);

  Supervisor supervisor(loop, *cycle, make_naming(config), config.log.status_interval_s);
  ServiceLink service(config, loop, *cycle, supervisor);
  std::unique_ptr<DdsLink> dds;
  if (config.dds.enabled) {
    try {
      dds = std::make_unique<DdsLink>(config, loop, *cycle);
    } catch (const std::exception& e) {
      spdlog::critical("start-up failed: dds: {}", e.what());
      cycle->deactivate();
      return 1;
    }
    supervisor.on_event = [&dds](const rt::Event& e) { dds->on_event(e); };
    supervisor.on_sample = [&dds](const CycleSample& s) { dds->on_sample(s); };
  }

  // The RT thread sets itself up, reports, then waits for the go (or the order to give up).
  std::promise<rt::RtReport> report_promise;
  auto report_future = report_promise.get_future();
  std::atomic<int> go{0};  // 0 wait, 1 run, -1 abandon; relaxed would do, acquire/release documents the handoff
  std::thread rt_thread([&] {
    report_promise.set_value(rt::prepare_current_thread(settings));
    while (go.load(std::memory_order_acquire) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (go.load(std::memory_order_acquire) == 1) loop.run();
  });
  const rt::RtReport thread_report = report_future.get();
  log_report(thread_report);
  const auto self_check = evaluate(read_system_facts(process_report, thread_report),
                                   {config.rt.cpu, config.rt.lock_memory, config.rt.priority > 0});
  std::string missing;
  for (const auto& item : self_check) {
    if (item.ok) spdlog::info("rt check: {}: {}", item.name, item.detail);
    else spdlog::warn("rt check: {}: {} (fix: {})", item.name, item.detail, item.fix);
    if (!item.ok) missing += fmt::format("\n  {}: {}; fix: {}", item.name, item.detail, item.fix);
  }
  if (config.rt.enforce && (!thread_report.all_ok() || !missing.empty())) {
    spdlog::critical("rt.enforce is on and the machine is not ready for real time:{}{}", missing,
                     thread_report.all_ok() ? std::string{} : "\n  " + thread_report.failures());
    go.store(-1, std::memory_order_release);
    rt_thread.join();
    cycle->deactivate();
    return 1;
  }

  spdlog::info("motiond running: {} Hz, {} bus(es), {} group(s), clock {}{}", 1e9 / static_cast<double>(loop.config().period_ns),
               cycle->bus_count(), cycle->group_count(), config::word_of(config.clock),
               options.duration_s > 0 ? fmt::format(", for {} s", options.duration_s) : std::string{});
  go.store(1, std::memory_order_release);

  // The supervisor's tick doubles as the signal wait: 10 ms is fast enough to keep the rings
  // drained at 1 kHz (4096 samples = 4 s of slack).
  int signals_seen = 0;
  while (true) {
    timespec tick{0, 10'000'000};
    const int sig = sigtimedwait(&signals, nullptr, &tick);
    if (sig == SIGINT || sig == SIGTERM) {
      ++signals_seen;
      if (signals_seen == 1) {
        spdlog::info("{}: stopping: ramping down and disabling", sig == SIGINT ? "SIGINT" : "SIGTERM");
        loop.request_shutdown();
      } else {
        spdlog::warn("second signal: stopping now");
        loop.request_stop();
        stall.release();
      }
    }
    if (sig == SIGHUP || sig == SIGUSR1) service.on_signal(sig);
    supervisor.poll();
    service.tick();
    if (dds) dds->tick();
    if (loop.finished()) break;
  }
  rt_thread.join();
  supervisor.poll();
  service.finish();
  cycle->deactivate();

  const RunSummary summary = collect(config, loop, *cycle, supervisor);
  spdlog::info("summary\n{}", format_summary(summary));
  if (!options.stats_json.empty()) {
    std::ofstream out(options.stats_json);
    out << summary_json(summary).dump(2) << '\n';
    if (!out) {
      spdlog::error("cannot write {}", options.stats_json);
      return 1;
    }
  }
  return 0;
}

}  // namespace motion::daemon
