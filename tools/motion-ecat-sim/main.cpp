// motion-ecat-sim: a simulated EtherCAT segment of CiA 402 drives on one Ethernet interface.
// Runs until SIGTERM/SIGINT; then writes the SYNC0 log (if asked) and a summary line.
#include <CLI/CLI.hpp>

#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <sstream>

#include "drivers/ethercat/raw_socket_port.hpp"
#include "rt/clock.hpp"
#include "rt/rt_setup.hpp"
#include "tools/common/stop_signals.hpp"
#include "tools/motion-ecat-sim/segment.hpp"

namespace {

// The simulated link goes down by taking our end of the link down: the master's end loses its carrier.
bool set_link(const std::string& interface, bool up) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  bool ok = ::ioctl(fd, SIOCGIFFLAGS, &ifr) == 0;
  if (ok) {
    ifr.ifr_flags = static_cast<short>(up ? (ifr.ifr_flags | IFF_UP) : (ifr.ifr_flags & ~IFF_UP));
    ok = ::ioctl(fd, SIOCSIFFLAGS, &ifr) == 0;
  }
  ::close(fd);
  return ok;
}

std::vector<std::uint64_t> numbers(const std::string& s) {
  std::vector<std::uint64_t> v;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ':')) v.push_back(std::stoull(part, nullptr, 0));
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace motion;
  CLI::App app{"Simulated EtherCAT segment: CiA 402 drives over CoE with distributed clocks"};
  std::string interface;
  ecatsim::SegmentParams p;
  std::string drift_list, sync_log, drop, wrong_wkc, safe_op, drive_fault, link_down, identity;
  int priority = 70;
  app.add_option("--interface", interface, "Ethernet interface (a veth end)")->required();
  app.add_option("--slaves", p.slaves, "number of slaves on the line")->required()->check(CLI::Range(1, 64));
  app.add_option("--drift-ppm", drift_list, "per-slave clock drift, comma-separated (e.g. 100,-100)");
  app.add_option("--hop-delay-ns", p.hop_delay_ns, "delay from one slave's port to the next, each way")->capture_default_str();
  app.add_option("--vendor-id", p.identity.vendor_id, "vendor id in every SII")->capture_default_str();
  app.add_option("--product-code", p.identity.product_code, "product code in every SII")->capture_default_str();
  app.add_option("--identity", identity, "POS:VENDOR:PRODUCT for one slave (a mismatching drive)");
  app.add_option("--drop", drop, "FROM[:COUNT]: lose cyclic frames FROM.. (counted from 1)");
  app.add_option("--wrong-wkc", wrong_wkc, "FROM[:COUNT]: slave 0 ignores the LRW of these cyclic frames");
  app.add_option("--safe-op", safe_op, "AT:SLAVE:ALCODE: the slave falls to SAFE-OP with the AL status code");
  app.add_option("--drive-fault", drive_fault, "AT:SLAVE[:CODE]: drive fault with a CoE emergency");
  app.add_option("--link-down", link_down, "AT:MS: take the link down at cyclic frame AT for MS ms");
  app.add_option("--sync-log", sync_log, "write every slave's SYNC0 host times here on exit");
  app.add_option("--priority", priority, "SCHED_FIFO priority of the segment (0: normal)")->capture_default_str();
  app.add_option("--inertia", p.plant.inertia_kgm2, "motor + load inertia, kg m²")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::stringstream ds(drift_list);
    for (std::string d; std::getline(ds, d, ',');) p.drift_ppm.push_back(std::stod(d));
    if (!drop.empty()) {
      const auto v = numbers(drop);
      p.faults.drop_from = v.at(0);
      p.faults.drop_count = v.size() > 1 ? v[1] : 1;
    }
    if (!wrong_wkc.empty()) {
      const auto v = numbers(wrong_wkc);
      p.faults.wrong_wkc_from = v.at(0);
      p.faults.wrong_wkc_count = v.size() > 1 ? v[1] : 1;
    }
    if (!safe_op.empty()) {
      const auto v = numbers(safe_op);
      p.faults.safe_op_at = v.at(0);
      p.faults.safe_op_slave = v.at(1);
      p.faults.safe_op_code = static_cast<std::uint16_t>(v.at(2));
    }
    if (!drive_fault.empty()) {
      const auto v = numbers(drive_fault);
      p.faults.drive_fault_at = v.at(0);
      p.faults.drive_fault_slave = v.at(1);
      if (v.size() > 2) p.faults.drive_fault_code = static_cast<std::uint16_t>(v[2]);
    }
    if (!identity.empty()) {
      const auto v = numbers(identity);
      ecatsim::SlaveIdentity id = p.identity;
      id.vendor_id = static_cast<std::uint32_t>(v.at(1));
      id.product_code = static_cast<std::uint32_t>(v.at(2));
      p.identity_overrides.emplace_back(v.at(0), id);
    }
    std::uint64_t link_at = 0;
    rt::Nanos link_ms = 0;
    if (!link_down.empty()) {
      const auto v = numbers(link_down);
      link_at = v.at(0);
      link_ms = static_cast<rt::Nanos>(v.at(1));
    }

    rt::RtSettings rs;
    rs.priority = priority;
    const rt::RtReport r1 = rt::prepare_process(rs);
    const rt::RtReport r2 = rt::prepare_current_thread(rs);
    if (!r1.all_ok() || !r2.all_ok()) std::fprintf(stderr, "motion-ecat-sim: real-time set-up: %s\n", (r1.failures() + r2.failures()).c_str());
    const tools::StopSignals stop;

    drivers::ethercat::RawSocketPort port(interface);
    ecatsim::Segment seg(p, rt::monotonic_now());
    seg.log_sync0(!sync_log.empty());
    std::uint8_t buf[drivers::ethercat::kMaxFrameBytes];
    bool link_is_down = false, link_done = false;
    rt::Nanos link_up_at = 0;
    std::uint64_t send_failures = 0;
    while (!stop.requested()) {
      port.wait_readable(rt::kNanosPerMilli);
      std::size_t len = 0;
      rt::Nanos rx = 0;
      while (port.receive(buf, sizeof buf, len, rx)) {
        // The link goes down behind cyclic frame AT: on the next frame, which is not answered.
        // Taking it down right after sending AT could drop AT's reply still queued in the veth.
        if (link_at != 0 && !link_done && seg.cyclic_frames() >= link_at) {
          link_done = true;
          link_is_down = set_link(interface, false);
          link_up_at = rt::monotonic_now() + link_ms * rt::kNanosPerMilli;
          continue;
        }
        if (seg.process(buf, len, sizeof buf, rx) && !port.send(buf, len)) ++send_failures;
      }
      const rt::Nanos now = rt::monotonic_now();
      seg.tick(now);
      if (link_is_down && now >= link_up_at) link_is_down = !set_link(interface, true);
    }
    if (link_is_down) set_link(interface, true);
    if (!sync_log.empty()) seg.write_sync0_log(sync_log);
    std::fprintf(stderr, "motion-ecat-sim: %llu frames (%llu cyclic), %llu dropped on purpose, %llu malformed, %llu not sent\n",
                 static_cast<unsigned long long>(seg.frames()), static_cast<unsigned long long>(seg.cyclic_frames()),
                 static_cast<unsigned long long>(seg.dropped()), static_cast<unsigned long long>(seg.malformed()),
                 static_cast<unsigned long long>(send_failures));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "motion-ecat-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
