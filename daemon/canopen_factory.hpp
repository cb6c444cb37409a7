#pragma once

#include <memory>

#include "config/config.hpp"
#include "drivers/bus.hpp"

namespace motion::daemon {

/// A `backend: canopen` bus from the config: one CiA 402 node per axis on a SocketCAN
/// interface, PDO mappings from the axes' `can` sections or the mode's standard set. The bus
/// checks mapping against mode and the bus load at construction. Set-up only; throws
/// std::runtime_error naming the bus and the config file.
std::unique_ptr<drivers::Bus> make_canopen_bus(const config::Config& config, const config::BusConfig& bus);

}  // namespace motion::daemon
