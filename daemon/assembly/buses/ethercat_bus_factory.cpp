#include "daemon/assembly/buses/ethercat_bus_factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "daemon/assembly/buses/canopen_bus_factory.hpp"
#include "drivers/ethercat/ethercat_bus.hpp"
#include "drivers/ethercat/raw_socket_port.hpp"

namespace motion::daemon {
namespace {

using Objects = std::vector<std::pair<std::uint16_t, std::uint8_t>>;

Objects objects_from(const std::vector<std::vector<int>>& list, const std::string& key) {
  Objects out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].size() != 2 || list[i][0] < 0 || list[i][0] > 0xFFFF || list[i][1] < 0 || list[i][1] > 0xFF) {
      throw std::runtime_error(key + "[" + std::to_string(i) + "]: each mapped object is [index, sub-index]");
    }
    out.emplace_back(static_cast<std::uint16_t>(list[i][0]), static_cast<std::uint8_t>(list[i][1]));
  }
  return out;
}

/// A port that is never opened: the bus's constructor validates its parameters with it.
class UnopenedPort final : public drivers::ethercat::EcatPort {
 public:
  bool send(const std::uint8_t*, std::size_t) noexcept override { return false; }
  bool receive(std::uint8_t*, std::size_t, std::size_t&, rt::Nanos&) noexcept override { return false; }
  bool wait_readable(rt::Nanos) noexcept override { return false; }
  drivers::ethercat::MacAddress mac() const noexcept override { return {}; }
};

/// The reason of an error that starts with "<origin>: ", and that origin's key.
config::Finding finding_from(const std::string& what, const drivers::ethercat::EthercatBusParams& p, std::size_t bus_index) {
  for (const auto& a : p.axes) {
    const std::string prefix = a.origin + ": ";
    if (what.compare(0, prefix.size(), prefix) == 0) return {a.origin, what.substr(prefix.size())};
  }
  return {"buses[" + std::to_string(bus_index) + "].axes", what};
}

}  // namespace

drivers::ethercat::EthercatBusParams ethercat_params(const config::Config& c, const config::BusConfig& b) {
  drivers::ethercat::EthercatBusParams p;
  p.name = b.name;
  p.interface = b.interface;
  p.period_ns = c.rt.period_us * rt::kNanosPerMicro;
  p.sync0_shift_ns = rt::from_seconds(b.sync0_shift_us * 1e-6);
  p.lost_frame_limit = static_cast<std::uint32_t>(b.lost_frame_limit);
  p.wkc_error_limit = static_cast<std::uint32_t>(b.wkc_error_limit);
  p.watchdog_ns = rt::from_seconds(b.watchdog_ms * 1e-3);
  for (const auto& name : b.axes) {
    const auto it = std::find_if(c.axes.begin(), c.axes.end(), [&](const auto& a) { return a.name == name; });
    if (it == c.axes.end()) throw std::runtime_error("bus '" + b.name + "': axis '" + name + "' is not defined");
    const config::AxisConfig& a = *it;
    const std::string key = "axes[" + std::to_string(it - c.axes.begin()) + "].ethercat";
    if (a.ethercat.position < 0) {
      throw std::runtime_error("bus '" + b.name + "': axis '" + a.name + "' has no ethercat.position");
    }
    drivers::ethercat::EthercatAxisParams ax;
    ax.name = a.name;
    ax.position = static_cast<std::uint16_t>(a.ethercat.position);
    ax.vendor_id = static_cast<std::uint32_t>(a.ethercat.vendor_id);
    ax.product_code = static_cast<std::uint32_t>(a.ethercat.product_code);
    ax.mode = operating_mode(a.ethercat.mode);
    ax.rx_objects = objects_from(a.ethercat.rx_objects, key + ".rx_objects");
    ax.tx_objects = objects_from(a.ethercat.tx_objects, key + ".tx_objects");
    ax.scaling.counts_per_rev = a.encoder_counts_per_rev;
    ax.scaling.gear_ratio = a.ethercat.gear_ratio;
    ax.scaling.rated_torque_mnm = static_cast<std::uint32_t>(a.ethercat.rated_torque_mnm);
    ax.origin = key;
    p.axes.push_back(std::move(ax));
  }
  return p;
}

std::unique_ptr<drivers::Bus> make_ethercat_bus(const config::Config& c, const config::BusConfig& b, const Transports& t) {
  try {
    const drivers::ethercat::EthercatBusParams p = ethercat_params(c, b);
    std::unique_ptr<drivers::ethercat::EcatPort> port =
        t.ecat_port ? t.ecat_port(b) : std::make_unique<drivers::ethercat::RawSocketPort>(b.interface);
    return std::make_unique<drivers::ethercat::EthercatBus>(p, std::move(port), t.ethercat_time_base);
  } catch (const std::exception& e) {
    throw std::runtime_error("bus '" + b.name + "': " + e.what());
  }
}

std::vector<config::Finding> check_ethercat_buses(const config::Config& c) {
  std::vector<config::Finding> found;
  int seen = 0;
  for (std::size_t bi = 0; bi < c.buses.size(); ++bi) {
    const config::BusConfig& b = c.buses[bi];
    if (b.backend != config::BackendKind::kEthercat) continue;
    const std::string key = "buses[" + std::to_string(bi) + "]";
    if (++seen > 1) {
      found.push_back({key + ".backend", "one ethercat bus per motiond: the loop sleeps on that segment's clock"});
      continue;
    }
    if (c.clock != config::ClockKind::kReal) {
      found.push_back({key + ".backend", "an ethercat bus runs on clock: real (its slaves keep real time)"});
    }
    drivers::ethercat::EthercatBusParams p;
    try {
      p = ethercat_params(c, b);
    } catch (const std::exception& e) {
      found.push_back({key + ".axes", e.what()});
      continue;
    }
    try {
      drivers::ethercat::EthercatBus check(p, std::make_unique<UnopenedPort>());
    } catch (const std::invalid_argument& e) {
      found.push_back(finding_from(e.what(), p, bi));
    }
  }
  return found;
}

}  // namespace motion::daemon
