#pragma once

#include <memory>
#include <vector>

#include "config/config.hpp"
#include "config/loader.hpp"
#include "daemon/assembly/transports.hpp"
#include "drivers/bus.hpp"
#include "drivers/canopen/canopen_bus_params.hpp"

namespace motion::daemon {

/// The CANopen parameters of a `backend: canopen` bus: one CiA 402 node per axis, PDO mappings
/// from the axes' `can` sections or the mode's standard set. Each axis and PDO carries its
/// config key as its origin ("axes[2].can.rpdos[0]"), so errors can point back at it. Throws
/// std::runtime_error for an axis that is not defined or has no node id.
drivers::canopen::CanOpenBusParams canopen_params(const config::Config& config, const config::BusConfig& bus);

/// A configured axis's CiA 402 mode as the drivers write it (6060h).
drivers::OperatingMode operating_mode(config::DriveMode mode) noexcept;

/// The bus itself on the port `transports` gives, by default its SocketCAN interface (own frames
/// looped back: the kernel's stamp of each SYNC is the DC reference). Set-up only; throws
/// std::runtime_error naming the bus.
std::unique_ptr<drivers::Bus> make_canopen_bus(const config::Config& config, const config::BusConfig& bus,
                                               const Transports& transports);

/// The loader's check of every canopen bus: each PDO fits a frame and maps known objects, each
/// axis's mapping carries what its mode needs, and the bus load stays within 80 % (the finding
/// says how many axes would fit). Reported at the keys in question.
std::vector<config::Finding> check_canopen_buses(const config::Config& config);

}  // namespace motion::daemon
