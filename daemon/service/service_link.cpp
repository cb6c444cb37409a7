#include "daemon/service/service_link.hpp"

#include <signal.h>

#include <filesystem>

#include <spdlog/spdlog.h>

#include "config/hash.hpp"
#include "config/loader.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "rt/clock.hpp"

namespace motion::daemon {

ServiceLink::ServiceLink(const config::Config& config, rt::CycleLoop& loop, MotionCycle& cycle, Supervisor& supervisor)
    : config_(config),
      loop_(loop),
      cycle_(cycle),
      supervisor_(supervisor),
      feeder_(notifier_.watchdog_timeout_ns()),
      recorder_(std::make_unique<FlightRecorder>(cycle.group_count(), static_cast<std::size_t>(config.recorder.cycles))) {
  std::vector<std::string> groups;
  std::vector<std::vector<std::string>> axes;
  for (std::size_t g = 0; g < config.groups.size(); ++g) {
    groups.push_back(config.groups[g].name);
    axes.push_back(group_axis_names(config, g));
  }
  dumper_ = std::make_unique<FaultDumper>(*recorder_, resolve_state_directory(config.recorder.directory), groups, axes);
  cycle_.set_recorder(recorder_.get());
  supervisor_.on_fault = [this](const rt::Event& e) { return "recorder " + dumper_->on_fault(e); };
  // STATUS as often as the watchdog is checked, or once a second without one.
  status_period_ns_ = feeder_.interval_ns() > 0 ? feeder_.interval_ns() : rt::kNanosPerSecond;
  if (notifier_.enabled()) {
    spdlog::info("systemd: notify socket set, watchdog {}", notifier_.watchdog_timeout_ns() > 0
                                                                 ? fmt::format("{} ms, fed every {} ms",
                                                                               notifier_.watchdog_timeout_ns() / 1'000'000,
                                                                               feeder_.interval_ns() / 1'000'000)
                                                                 : std::string("off"));
  }
  spdlog::info("flight recorder: last {} cycles per group, dumps to {}", config.recorder.cycles, dumper_->directory());
}

std::string ServiceLink::status_line() const {
  const auto& s = supervisor_.latest_stats();
  return fmt::format("cycles {} | wake p99 {:.1f} us | overruns {} | faults {}{}", loop_.cycle_counter(),
                     static_cast<double>(s.wake_p99) / 1e3, s.overruns, supervisor_.faults_logged(),
                     ready_sent_ ? "" : " | starting");
}

void ServiceLink::tick() {
  const rt::Nanos now = rt::monotonic_now();
  const std::uint64_t counter = loop_.cycle_counter();

  if (!ready_sent_ && cycle_.buses_ok() &&
      cycle_.clean_cycles() >= static_cast<std::uint64_t>(config_.rt.ready_after_cycles)) {
    ready_sent_ = true;
    notifier_.ready();
    spdlog::info("ready: {} clean cycles with every bus operational", config_.rt.ready_after_cycles);
  }
  if (feeder_.should_ping(now, counter)) notifier_.watchdog();
  if (now >= next_status_) {
    next_status_ = now + status_period_ns_;
    notifier_.status(status_line());
  }

  if (!config_.estop.input_file.empty()) {
    std::error_code ec;
    const bool present = std::filesystem::exists(config_.estop.input_file, ec);
    if (present && !estop_file_present_) estop("input file present");
    estop_file_present_ = present;
  }

  const std::string dumped = dumper_->poll();
  if (!dumped.empty()) spdlog::info("flight recorder: wrote {}", dumped);
}

void ServiceLink::estop(const char* why) {
  ++estops_;
  spdlog::warn("e-stop: {}", why);
  for (std::size_t g = 0; g < cycle_.group_count(); ++g) {
    GroupCommand c;
    c.type = GroupCommand::Type::kEStop;
    c.group = static_cast<std::uint8_t>(g);
    // The command ring has room for 64; a full ring here means the loop is not draining it,
    // which the watchdog already handles, so say it loudly rather than wait.
    if (!cycle_.commands().try_push(c)) spdlog::critical("e-stop: command ring full, group {} not reached", g);
  }
}

void ServiceLink::reload() {
  notifier_.reloading();
  if (config_.source == config::kEmbeddedSourceName) {
    spdlog::info("SIGHUP: running on the embedded default, nothing to re-read");
    notifier_.ready();
    return;
  }
  try {
    config::Config fresh = config::load_file(config_.source, config_checks());
    // Only the settings that are safe while running are applied; anything else waits for a restart.
    config::Config unsafe_view = fresh;
    unsafe_view.log = config_.log;
    if (config::canonical_text(unsafe_view) != config::canonical_text(config_)) {
      spdlog::warn("SIGHUP: {} changed more than log.*; those changes need a restart and are not applied",
                   config_.source);
    }
    config_.log = fresh.log;
    spdlog::set_level(spdlog::level::from_str(config_.log.level));
    supervisor_.set_status_interval(config_.log.status_interval_s);
    spdlog::info("SIGHUP: reloaded log.level {} and log.status_interval_s {} from {}", config_.log.level,
                 config_.log.status_interval_s, config_.source);
  } catch (const config::ConfigException& e) {
    for (const auto& err : e.errors()) spdlog::error("SIGHUP: {}", err.to_string());
    spdlog::error("SIGHUP: configuration invalid; keeping the running settings");
  }
  notifier_.ready();
}

void ServiceLink::on_signal(int sig) {
  if (sig == SIGHUP) reload();
  if (sig == SIGUSR1) estop("SIGUSR1");
}

void ServiceLink::finish() {
  notifier_.stopping();
  const std::string dumped = dumper_->flush_after_loop();
  if (!dumped.empty()) spdlog::info("flight recorder: wrote {}", dumped);
}

}  // namespace motion::daemon
