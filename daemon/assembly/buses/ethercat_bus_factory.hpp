#pragma once

#include <memory>
#include <vector>

#include "config/config.hpp"
#include "config/loader.hpp"
#include "daemon/assembly/transports.hpp"
#include "drivers/bus.hpp"
#include "drivers/ethercat/ethercat_bus_params.hpp"

namespace motion::daemon {

/// The EtherCAT parameters of a `backend: ethercat` bus: one CiA 402 slave per axis at its
/// `ethercat.position`, checked against its identity, PDOs from `ethercat.rx_objects` /
/// `tx_objects` or the mode's default set. Each axis carries its config key as its origin
/// ("axes[2].ethercat"). Throws std::runtime_error for an axis that is not defined or has no
/// position.
drivers::ethercat::EthercatBusParams ethercat_params(const config::Config& config, const config::BusConfig& bus);

/// The bus on the port `transports` gives, by default a raw socket on its interface, with the
/// loop's time base steered to the segment's reference clock (`transports.ethercat_time_base`,
/// which the loop must sleep on). Set-up only; throws std::runtime_error naming the bus.
std::unique_ptr<drivers::Bus> make_ethercat_bus(const config::Config& config, const config::BusConfig& bus,
                                                const Transports& transports);

/// The loader's check of every ethercat bus: the bus's own validation (positions 0..n−1 each
/// once, PDO mappings that carry what each mode needs, an image that fits one frame, the SYNC0
/// shift within the period), on the real clock, one EtherCAT bus per daemon (one loop time
/// base). Reported at the keys in question.
std::vector<config::Finding> check_ethercat_buses(const config::Config& config);

}  // namespace motion::daemon
