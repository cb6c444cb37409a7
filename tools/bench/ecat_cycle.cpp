// motion-ecat-cycle: the EtherCAT master's cycle on its own, for measurements. Brings up the
// segment on --interface (motion-ecat-sim on the other end of a veth pair), runs the RT loop on
// the DC-locked time base for --seconds with every drive enabled and holding position in CSP, and
// writes what it measured as JSON: wake latency (cyclictest's definition), the DC phase error as
// the master measures it, frames lost. Exit code 1 on a bus fault or a bring-up failure.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

#include "drivers/cia402/drive_state.hpp"
#include "drivers/ethercat/ethercat_bus.hpp"
#include "drivers/ethercat/raw_socket_port.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/rt_setup.hpp"

namespace {

using namespace motion;

class Task final : public rt::CycleTask, public drivers::EventSink {
 public:
  explicit Task(drivers::ethercat::EthercatBus& bus) : bus_(bus) {}
  void post(rt::Severity s, rt::EventCode, int, double, double, const std::uint8_t*, std::size_t) noexcept override {
    if (s == rt::Severity::kFault) fault = true;
  }
  bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes&) noexcept override {
    bus_.receive(t.t_k, image_, *this);
    for (std::size_t i = 0; i < image_.axis_count; ++i) {
      const auto s = drivers::cia402::decode_state(image_.feedback[i].statusword);
      image_.command[i].controlword = drivers::cia402::next_controlword(
          s, fault || !bus_.operational() ? drivers::cia402::Goal::kDisabled : drivers::cia402::Goal::kEnabled);
      image_.command[i].mode = drivers::OperatingMode::kCyclicSyncPosition;
      if (s != drivers::cia402::DriveState::kOperationEnabled) image_.command[i].target_position_rad = image_.feedback[i].position_rad;
    }
    bus_.transmit(t.t_k, image_, *this);
    return !t.shutdown_requested;
  }
  bool fault = false;

 private:
  drivers::ethercat::EthercatBus& bus_;
  drivers::ProcessImage image_{};
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"EtherCAT master cycle measurement (run inside the master's network namespace)"};
  std::string interface, json;
  int slaves = 2, priority = 80;
  double seconds = 10;
  int period_us = 1000;
  app.add_option("--interface", interface, "the master's end of the veth pair")->required();
  app.add_option("--slaves", slaves, "slaves on the segment")->check(CLI::Range(1, 8));
  app.add_option("--period-us", period_us, "cycle period")->check(CLI::Range(100, 100000));
  app.add_option("--seconds", seconds, "how long to run");
  app.add_option("--priority", priority, "SCHED_FIFO priority");
  app.add_option("--json", json, "write the figures here");
  CLI11_PARSE(app, argc, argv);
  try {
    drivers::ethercat::EthercatBusParams p;
    p.interface = interface;
    p.period_ns = period_us * rt::kNanosPerMicro;
    p.lost_frame_limit = 1000000;  // measure, do not stop: losses are counted
    for (int i = 0; i < slaves; ++i) {
      drivers::ethercat::EthercatAxisParams a;
      a.name = "axis" + std::to_string(i);
      a.position = static_cast<std::uint16_t>(i);
      p.axes.push_back(a);
    }
    rt::SteeredClock clock;
    drivers::ethercat::EthercatBus bus(p, std::make_unique<drivers::ethercat::RawSocketPort>(interface), &clock);
    bus.activate();
    Task task(bus);
    rt::LoopConfig cfg;
    cfg.period_ns = p.period_ns;
    cfg.overrun_limit = 0;
    cfg.shutdown_after_cycles = static_cast<std::uint64_t>(seconds * 1e9 / static_cast<double>(p.period_ns));
    rt::CycleLoop loop(clock, cfg, task);
    rt::RtSettings rs;
    rs.priority = priority;
    rt::prepare_process(rs);
    std::thread th([&] {
      rt::prepare_current_thread(rs);
      loop.run();
    });
    th.join();
    const rt::StatsSummary s = rt::summarize(loop.stats());
    const auto& d = bus.diagnostics();
    const auto& lock = bus.dc_lock();
    const bool reached_op = bus.operational();
    char out[1024];
    std::snprintf(out, sizeof out,
                  "{\n  \"period_us\": %d,\n  \"cycles\": %llu,\n  \"wake_latency_ns\": {\"p99\": %lld, \"max\": %lld},\n"
                  "  \"dc_phase_error_ns\": {\"mean\": %.0f, \"p99\": %lld, \"max\": %.0f},\n"
                  "  \"frames_lost\": %llu,\n  \"max_lost_in_row\": %u,\n  \"operational\": %s\n}\n",
                  period_us, static_cast<unsigned long long>(s.cycles), static_cast<long long>(s.wake_p99),
                  static_cast<long long>(s.wake_max), lock.mean_error_ns(), static_cast<long long>(lock.histogram().abs_percentile(0.99)),
                  lock.max_abs_error_ns(), static_cast<unsigned long long>(d.frames_lost), d.max_lost_in_row,
                  reached_op ? "true" : "false");
    if (!json.empty()) std::ofstream(json) << out;
    std::fputs(out, stdout);
    bus.deactivate();
    return reached_op && !task.fault ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "motion-ecat-cycle: %s\n", e.what());
    return 1;
  }
}
