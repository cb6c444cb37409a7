#include "daemon/assembly/bus_factory.hpp"

#include <stdexcept>

#include "daemon/assembly/buses/canopen_bus_factory.hpp"
#include "daemon/assembly/buses/ethercat_bus_factory.hpp"
#include "rt/capacities.hpp"

namespace motion::daemon {

std::unique_ptr<drivers::Bus> make_bus(const config::Config& c, const config::BusConfig& b, const Transports& t) {
  if (b.axes.size() > rt::kMaxAxes) throw std::runtime_error("bus '" + b.name + "': too many axes");
  switch (b.backend) {
    case config::BackendKind::kSim: return make_sim_bus(c, b);
    case config::BackendKind::kCanOpen: return make_canopen_bus(c, b, t);
    case config::BackendKind::kEthercat: return make_ethercat_bus(c, b, t);
  }
  throw std::runtime_error("bus '" + b.name + "': backend is not available");
}

}  // namespace motion::daemon
