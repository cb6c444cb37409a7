#include "daemon/assembly/buses/canopen_bus_factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "drivers/canopen/bus_load.hpp"
#include "drivers/canopen/canopen_bus.hpp"
#include "drivers/canopen/pdo_mapping.hpp"
#include "drivers/cia402/operating_mode.hpp"
#include "drivers/canopen/socket_can_port.hpp"

namespace motion::daemon {
namespace {

using drivers::canopen::CanOpenPdoParams;

rt::Nanos ms(double v) { return rt::from_seconds(v * 1e-3); }

std::vector<CanOpenPdoParams> pdos_from(const std::vector<std::vector<std::vector<int>>>& list, const std::string& key) {
  std::vector<CanOpenPdoParams> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    CanOpenPdoParams pdo;
    pdo.origin = key + "[" + std::to_string(i) + "]";
    for (const auto& object : list[i]) {
      if (object.size() != 2) throw std::runtime_error(pdo.origin + ": each mapped object is [index, sub-index]");
      pdo.objects.emplace_back(static_cast<std::uint16_t>(object[0]), static_cast<std::uint8_t>(object[1]));
    }
    out.push_back(std::move(pdo));
  }
  return out;
}

/// The reason of an error that starts with "<origin>: ".
std::string reason_after(const std::string& what, const std::string& origin) {
  const std::string prefix = origin + ": ";
  return what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what;
}

}  // namespace

drivers::OperatingMode operating_mode(config::DriveMode mode) noexcept {
  switch (mode) {
    case config::DriveMode::kCsp: return drivers::OperatingMode::kCyclicSyncPosition;
    case config::DriveMode::kCsv: return drivers::OperatingMode::kCyclicSyncVelocity;
    case config::DriveMode::kCst: return drivers::OperatingMode::kCyclicSyncTorque;
  }
  return drivers::OperatingMode::kCyclicSyncTorque;
}

drivers::canopen::CanOpenBusParams canopen_params(const config::Config& c, const config::BusConfig& b) {
  drivers::canopen::CanOpenBusParams p;
  p.name = b.name;
  p.interface = b.interface;
  p.bitrate_bps = static_cast<std::uint32_t>(b.bitrate_bps);
  p.period_ns = c.rt.period_us * rt::kNanosPerMicro;
  p.master_heartbeat_ns = ms(b.master_heartbeat_ms);
  p.drive_consumer_time_ns = ms(b.drive_consumer_time_ms);
  p.boot_timeout_ns = ms(b.boot_timeout_ms);
  p.stale_after_cycles = static_cast<std::uint32_t>(b.stale_after_cycles);
  p.frame_error_limit = static_cast<std::uint32_t>(b.frame_error_limit);
  for (const auto& name : b.axes) {
    const auto it = std::find_if(c.axes.begin(), c.axes.end(), [&](const auto& a) { return a.name == name; });
    if (it == c.axes.end()) throw std::runtime_error("bus '" + b.name + "': axis '" + name + "' is not defined");
    const config::AxisConfig& a = *it;
    const std::string key = "axes[" + std::to_string(it - c.axes.begin()) + "].can";
    if (a.can.node_id == 0) throw std::runtime_error("bus '" + b.name + "': axis '" + a.name + "' has no can.node_id");
    drivers::canopen::CanOpenAxisParams ax;
    ax.name = a.name;
    ax.node_id = static_cast<std::uint8_t>(a.can.node_id);
    ax.mode = operating_mode(a.can.mode);
    ax.scaling.counts_per_rev = a.encoder_counts_per_rev;
    ax.scaling.gear_ratio = a.can.gear_ratio;
    ax.scaling.rated_torque_mnm = static_cast<std::uint32_t>(a.can.rated_torque_mnm);
    ax.heartbeat_producer_ns = ms(a.can.heartbeat_producer_ms);
    ax.heartbeat_consumer_ns = ms(a.can.heartbeat_consumer_ms);
    ax.abort_connection_option = static_cast<std::int16_t>(a.can.abort_connection_option);
    ax.origin = key;
    if (a.can.rpdos.empty()) {
      const std::uint16_t target = ax.mode == drivers::OperatingMode::kCyclicSyncPosition   ? 0x607A
                                   : ax.mode == drivers::OperatingMode::kCyclicSyncVelocity ? 0x60FF
                                                                                            : 0x6071;
      ax.rpdos.push_back({{{0x6040, 0}, {target, 0}}, key});
    } else {
      ax.rpdos = pdos_from(a.can.rpdos, key + ".rpdos");
    }
    if (a.can.tpdos.empty()) {
      ax.tpdos.push_back({{{0x6041, 0}, {0x6064, 0}}, key});
      ax.tpdos.push_back({{{0x606C, 0}, {0x6077, 0}}, key});
    } else {
      ax.tpdos = pdos_from(a.can.tpdos, key + ".tpdos");
    }
    p.axes.push_back(std::move(ax));
  }
  return p;
}

std::unique_ptr<drivers::Bus> make_canopen_bus(const config::Config& c, const config::BusConfig& b, const Transports& t) {
  const drivers::canopen::CanOpenBusParams p = canopen_params(c, b);
  try {
    std::unique_ptr<drivers::canopen::CanPort> port =
        t.can_port ? t.can_port(b)
                   : std::make_unique<drivers::canopen::SocketCanPort>(b.interface,
                                                                       drivers::canopen::SocketCanPort::Options{true, true});
    return std::make_unique<drivers::canopen::CanOpenBus>(p, std::move(port));
  } catch (const std::exception& e) {
    throw std::runtime_error("bus '" + b.name + "': " + e.what());
  }
}

std::vector<config::Finding> check_canopen_buses(const config::Config& c) {
  using drivers::canopen::PdoMap;
  std::vector<config::Finding> found;
  for (std::size_t bi = 0; bi < c.buses.size(); ++bi) {
    const config::BusConfig& b = c.buses[bi];
    if (b.backend != config::BackendKind::kCanOpen) continue;
    const std::size_t before = found.size();
    drivers::canopen::CanOpenBusParams p;
    try {
      p = canopen_params(c, b);
    } catch (const std::exception& e) {
      found.push_back({"buses[" + std::to_string(bi) + "].axes", e.what()});
      continue;
    }
    for (const auto& ax : p.axes) {
      std::vector<PdoMap> rx, tx;
      const auto compile = [&found](const CanOpenPdoParams& pdo, bool receive, std::vector<PdoMap>& out) {
        try {
          out.push_back(PdoMap::compile(pdo.objects, receive, pdo.origin));
        } catch (const std::invalid_argument& e) {
          found.push_back({pdo.origin, reason_after(e.what(), pdo.origin)});
        }
      };
      for (const auto& pdo : ax.rpdos) compile(pdo, true, rx);
      for (const auto& pdo : ax.tpdos) compile(pdo, false, tx);
      if (rx.size() != ax.rpdos.size() || tx.size() != ax.tpdos.size()) continue;
      try {
        drivers::canopen::check_mapping_for_mode(rx, tx, ax.mode, ax.origin);
      } catch (const std::invalid_argument& e) {
        found.push_back({ax.origin, reason_after(e.what(), ax.origin) + " (mode " + std::string(drivers::cia402::mode_name(ax.mode)) + ")"});
      }
    }
    if (found.size() != before) continue;
    try {
      drivers::canopen::check_bus_load(drivers::canopen::CanOpenBus::load_input(p), p.bus_load_limit);
    } catch (const std::invalid_argument& e) {
      found.push_back({"buses[" + std::to_string(bi) + "].axes", e.what()});
    }
  }
  return found;
}

}  // namespace motion::daemon
