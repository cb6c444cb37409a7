#pragma once

#include <functional>
#include <memory>

#include "config/config.hpp"
#include "drivers/canopen/can_port.hpp"

namespace motion::daemon {

/// How the assembly reaches each bus's wire. Empty members open the real transport (a
/// SocketCAN socket on the bus's interface); tests and tools give in-process ones instead, so
/// the whole assembly (config → buses, groups, laws) runs without hardware. Set-up only.
struct Transports {
  std::function<std::unique_ptr<drivers::canopen::CanPort>(const config::BusConfig&)> can_port;
};

}  // namespace motion::daemon
