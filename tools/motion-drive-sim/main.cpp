// motion-drive-sim: simulated CiA 402 drive nodes on a SocketCAN interface. Runs until killed.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <vector>

#include "drivers/canopen/socket_can_port.hpp"
#include "rt/clock.hpp"
#include "rt/rt_setup.hpp"
#include "tools/common/stop_signals.hpp"
#include "tools/motion-drive-sim/drive_node.hpp"

int main(int argc, char** argv) {
  using namespace motion;
  CLI::App app{"Simulated CiA 402 servo drive nodes (CANopen) on a CAN interface"};
  std::string interface = "vcan0";
  std::vector<int> node_ids;
  drivesim::FaultFlags flags;
  drivesim::PlantParams plant;
  std::uint32_t seed = 1;
  app.add_option("--interface", interface, "CAN interface")->capture_default_str();
  app.add_option("--node-id", node_ids, "node id (repeat for several nodes)")->required()->check(CLI::Range(1, 127));
  app.add_option("--drift-ppm", flags.drift_ppm, "node clock drift in ppm (1013h time stamp)");
  app.add_option("--offset-us", flags.offset_us, "node clock offset in µs");
  app.add_flag("--silent", flags.silent, "never boot, never answer (a dead node)");
  app.add_option("--fault-after-ms", flags.fault_after_ms, "drive fault this long after NMT start");
  app.add_flag("--fault-without-emcy", flags.fault_without_emcy, "the fault sets the statusword only");
  app.add_option("--heartbeat-stop-after-ms", flags.heartbeat_stop_after_ms, "stop the heartbeat after NMT start");
  app.add_option("--suppress-tpdo-after-ms", flags.suppress_tpdo_after_ms, "suppress TPDOs after NMT start");
  app.add_option("--suppress-cycles", flags.suppress_cycles, "for this many SYNCs");
  app.add_option("--pdo-length-delta", flags.pdo_length_delta, "TPDO length ± bytes (short/long frames)");
  app.add_option("--sdo-delay-ms", flags.sdo_delay_ms, "delay every SDO answer");
  app.add_flag("--late-target-reached", flags.late_target_reached, "statusword quirk: target reached 50 cycles late");
  app.add_option("--bus-error-after-ms", flags.bus_error_after_ms, "emit a controller error frame after NMT start");
  app.add_flag("--bus-off", flags.bus_off, "the error frame reports bus-off (else error passive)");
  app.add_option("--inertia", plant.inertia_kgm2, "motor + load inertia, kg m²")->capture_default_str();
  app.add_option("--coulomb", plant.coulomb_nm, "Coulomb friction, N m")->capture_default_str();
  app.add_option("--viscous", plant.viscous_nms, "viscous friction, N m s/rad")->capture_default_str();
  app.add_option("--seed", seed, "seed of the garbage-frame generator");
  CLI11_PARSE(app, argc, argv);

  // A drive answers within its cycle: no page may fault once it runs (best effort, as root).
  const rt::RtReport rt_report = rt::prepare_process(rt::RtSettings{});
  if (!rt_report.all_ok()) std::fprintf(stderr, "motion-drive-sim: %s\n", rt_report.failures().c_str());
  const tools::StopSignals stop;
  try {
    drivers::canopen::SocketCanPort port(interface, {false, false});
    std::vector<std::unique_ptr<drivesim::DriveNode>> nodes;
    for (const int id : node_ids) {
      nodes.push_back(std::make_unique<drivesim::DriveNode>(static_cast<std::uint8_t>(id), plant, flags,
                                                            seed + static_cast<std::uint32_t>(id)));
    }
    for (auto& n : nodes) n->power_up(rt::monotonic_now(), port);
    drivers::canopen::CanFrame f;
    rt::Nanos now = rt::monotonic_now();
    rt::Nanos next_tick = now;
    // The 1 ms tick (plant, heartbeat, consumer check) rides on the wake-up a SYNC causes when
    // one comes within half a tick of it, so a cycle costs the node one wake-up, not two: wake-ups
    // and system calls are what a cycle costs inside user-mode Linux.
    constexpr rt::Nanos kTickSlack = rt::kNanosPerMilli / 2;
    while (!stop.requested()) {
      port.wait_readable(next_tick + kTickSlack - now);
      now = rt::monotonic_now();
      port.begin_batch();
      while (port.receive(f)) {
        for (auto& n : nodes) n->on_frame(f, now, port);
      }
      if (now >= next_tick - kTickSlack) {
        for (auto& n : nodes) n->tick(now, port);
        next_tick = now + rt::kNanosPerMilli;
      }
      port.flush();
    }
    for (auto& n : nodes) {
      std::fprintf(stderr, "motion-drive-sim: node %u: %u SYNCs, %llu frames could not be sent\n", n->node_id(),
                   n->syncs(), static_cast<unsigned long long>(n->send_failures()));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "motion-drive-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
