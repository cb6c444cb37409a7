// motion-soak: docs/faults.md row 20 as a tool, not a test. Runs the daemon's own cycle, supervisor
// and service link on the simulated bus for a bounded wall time, injecting random faults from
// rows 1–13 (those the simulated bus can produce), and reports injected against logged faults,
// whether every fault ended in its stop, RSS at start and end, and overruns. Exit 0 only when
// logged = injected, every fault ended in its stop and the RSS stayed flat.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "config/loader.hpp"
#include "daemon/assembly.hpp"
#include "daemon/service_link.hpp"
#include "daemon/supervisor.hpp"
#include "rt/clock.hpp"
#include "rt/rt_setup.hpp"
#include "tools/soak/fault_injector.hpp"

namespace {

using motion::soak::FaultKind;
using motion::soak::InjectionRecord;

std::uint64_t rss_kib() {
  std::ifstream in("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  in >> size >> resident;
  return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE)) / 1024;
}

struct Tally {
  std::uint64_t injected = 0;
  std::uint64_t logged = 0;       ///< the first fault after the injection had the expected code
  std::uint64_t stopped = 0;      ///< ended in the latched fault state
  std::uint64_t max_stop_delay = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"motion-soak - bounded run with random faults (docs/faults.md row 20)"};
  double duration_s = 600.0;
  std::uint64_t seed = 1;
  std::string clock_name = "sim";
  std::string json_path;
  std::string config_path;
  std::uint64_t rss_tolerance_kib = 1024;
  double speed = 10.0;
  app.add_option("--duration", duration_s, "wall-clock seconds (default 600)")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "random seed (default 1)");
  app.add_option("--clock", clock_name, "sim (default: as fast as the CPU allows) or real")->check(CLI::IsMember({"sim", "real"}));
  app.add_option("--config", config_path, "configuration (default: the embedded default)")->check(CLI::ExistingFile);
  app.add_option("--speed", speed, "simulated time runs at most this many times faster than the wall (default 10; 0 = flat out)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--json", json_path, "write the report as JSON here");
  app.add_option("--rss-tolerance-kib", rss_tolerance_kib, "allowed RSS growth from start to end (default 1024)");
  CLI11_PARSE(app, argc, argv);

  motion::config::Config config =
      config_path.empty() ? motion::config::load_embedded_default() : motion::config::load_file(config_path);
  config.clock = clock_name;
  config.rt.priority = 0;
  config.recorder.cycles = 200;
  const auto dump_dir = std::filesystem::temp_directory_path() / ("motion-soak-" + std::to_string(getpid()));
  config.recorder.directory = dump_dir.string();
  spdlog::set_level(std::getenv("MOTION_SOAK_TRACE") ? spdlog::level::info : spdlog::level::warn);  // the soak's report is the output; faults log at error

  motion::rt::RtSettings rt;
  rt.lock_memory = config.rt.lock_memory;
  rt.priority = 0;
  motion::rt::prepare_process(rt);

  auto cycle = motion::daemon::build_motion_cycle(config);
  cycle->activate();
  auto* bus = dynamic_cast<motion::drivers::SimBus*>(&cycle->bus(0));
  if (bus == nullptr) {
    std::fprintf(stderr, "motion-soak needs a simulated bus first\n");
    return 2;
  }
  std::unique_ptr<motion::rt::Clock> clock;
  motion::rt::SimClock* sim = nullptr;
  if (clock_name == "sim") {
    auto c = std::make_unique<motion::rt::SimClock>();
    sim = c.get();
    clock = std::move(c);
  } else {
    clock = std::make_unique<motion::rt::MonotonicClock>();
  }
  const motion::rt::LoopConfig loop_config = motion::daemon::loop_config(config, 0.0);
  motion::soak::FaultInjector injector(*cycle, *bus, sim, loop_config.overrun_limit, seed, speed);
  motion::rt::CycleLoop loop(*clock, loop_config, injector);

  motion::daemon::Supervisor supervisor(loop, *cycle, motion::daemon::make_naming(config), 0.0);
  motion::daemon::ServiceLink service(config, loop, *cycle, supervisor);

  std::deque<motion::rt::Event> faults;  // fault events not yet matched to an injection
  std::uint64_t fault_events = 0;
  std::uint64_t sequence_gaps = 0;
  std::uint64_t last_sequence = 0;
  supervisor.on_event = [&](const motion::rt::Event& e) {
    if (last_sequence != 0 && e.sequence != last_sequence + 1) ++sequence_gaps;
    last_sequence = e.sequence;
    if (e.severity != motion::rt::Severity::kFault) return;
    ++fault_events;
    faults.push_back(e);
  };

  std::map<FaultKind, Tally> by_kind;
  Tally total;
  std::uint64_t unmatched_faults = 0;
  const bool trace = std::getenv("MOTION_SOAK_TRACE") != nullptr;
  const auto finalize = [&](const InjectionRecord& r) {
    if (trace) {
      std::fprintf(stderr, "#%llu %s axis %d injected %llu stop %llu fault %llu done %llu first fault %s@%llu\n",
                   static_cast<unsigned long long>(r.id), motion::soak::fault_kind_name(r.kind), r.axis,
                   static_cast<unsigned long long>(r.injected_cycle), static_cast<unsigned long long>(r.stop_cycle),
                   static_cast<unsigned long long>(r.fault_cycle), static_cast<unsigned long long>(r.done_cycle),
                   faults.empty() ? "-" : motion::rt::event_name(faults.front().code),
                   static_cast<unsigned long long>(faults.empty() ? 0 : faults.front().cycle));
    }
    Tally& t = by_kind[r.kind];
    ++t.injected;
    ++total.injected;
    // Faults before this injection belong to nobody: they are unexpected.
    while (!faults.empty() && faults.front().cycle < r.injected_cycle) {
      ++unmatched_faults;
      faults.pop_front();
    }
    if (!faults.empty() && faults.front().cycle <= r.done_cycle && faults.front().code == motion::soak::expected_code(r.kind)) {
      ++t.logged;
      ++total.logged;
    }
    while (!faults.empty() && faults.front().cycle <= r.done_cycle) faults.pop_front();  // its cascade
    if (r.stopped) {
      ++t.stopped;
      ++total.stopped;
      const std::uint64_t delay = r.stop_cycle - r.injected_cycle;
      t.max_stop_delay = std::max(t.max_stop_delay, delay);
      total.max_stop_delay = std::max(total.max_stop_delay, delay);
    }
  };

  std::thread rt_thread([&] { loop.run(); });
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t rss_start = 0;
  std::uint64_t rss_max = 0;
  std::uint64_t dumps_seen = 0;
  bool shutdown_sent = false;
  while (!loop.finished()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::vector<InjectionRecord> done;
    InjectionRecord r;
    while (injector.records().try_pop(r)) done.push_back(r);
    supervisor.poll();  // every event posted before those records is drained here
    service.tick();
    for (const auto& d : done) finalize(d);
    // Dumps are checked and removed as they come, so a long soak does not fill the disk.
    std::error_code ec;
    for (const auto& f : std::filesystem::directory_iterator(dump_dir, ec)) {
      ++dumps_seen;
      std::filesystem::remove(f.path(), ec);
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (rss_start == 0 && elapsed > std::min(5.0, duration_s / 10)) rss_start = rss_kib();  // after warm-up
    rss_max = std::max(rss_max, rss_kib());
    if (elapsed >= duration_s && !shutdown_sent) {
      shutdown_sent = true;
      loop.request_shutdown();
    }
  }
  rt_thread.join();
  supervisor.poll();
  service.finish();
  const std::uint64_t rss_end = rss_kib();
  cycle->deactivate();
  std::filesystem::remove_all(dump_dir);

  const auto stats = motion::rt::summarize(loop.stats());
  const bool flat = rss_end <= rss_start + rss_tolerance_kib;
  const bool ok = total.injected > 0 && total.logged == total.injected && total.stopped == total.injected && flat &&
                  sequence_gaps == 0;

  nlohmann::json j;
  j["duration_s"] = duration_s;
  j["seed"] = seed;
  j["clock"] = clock_name;
  j["speed"] = speed;
  j["cycles"] = stats.cycles;
  j["overruns"] = stats.overruns;
  j["injected"] = total.injected;
  j["logged"] = total.logged;
  j["ended_in_stop"] = total.stopped;
  j["max_cycles_to_stop"] = total.max_stop_delay;
  j["fault_events"] = fault_events;
  j["unexpected_faults"] = unmatched_faults + faults.size();
  j["flight_recorder_dumps"] = service.dumper().dumps_written();
  j["dump_files_seen"] = dumps_seen;
  j["event_sequence_gaps"] = sequence_gaps;
  j["events_dropped"] = cycle->events().dropped();
  j["samples_dropped"] = cycle->samples().dropped();
  j["rss_kib"] = {{"start", rss_start}, {"end", rss_end}, {"max", rss_max}};
  for (const auto& [kind, t] : by_kind) {
    j["by_kind"][motion::soak::fault_kind_name(kind)] = {
        {"injected", t.injected}, {"logged", t.logged}, {"ended_in_stop", t.stopped}, {"max_cycles_to_stop", t.max_stop_delay}};
  }
  j["pass"] = ok;
  std::printf("%s\n", j.dump(2).c_str());
  if (!json_path.empty()) std::ofstream(json_path) << j.dump(2) << '\n';
  return ok ? 0 : 1;
}
