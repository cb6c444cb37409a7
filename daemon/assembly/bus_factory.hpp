#pragma once

#include <memory>

#include "config/config.hpp"
#include "daemon/assembly/transports.hpp"
#include "drivers/bus.hpp"

namespace motion::daemon {

/// A bus of the configuration, of its backend's kind (one file per kind under buses/).
/// Set-up only; throws std::runtime_error naming the bus.
std::unique_ptr<drivers::Bus> make_bus(const config::Config& config, const config::BusConfig& bus,
                                       const Transports& transports);

/// The simulated bus: its plant with the axes' true friction behind simulated CiA 402 drives.
std::unique_ptr<drivers::Bus> make_sim_bus(const config::Config& config, const config::BusConfig& bus);

}  // namespace motion::daemon
