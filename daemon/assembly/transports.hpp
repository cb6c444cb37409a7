#pragma once

#include <functional>
#include <memory>

#include "config/config.hpp"
#include "drivers/canopen/can_port.hpp"
#include "drivers/ethercat/ecat_port.hpp"
#include "rt/steered_clock.hpp"

namespace motion::daemon {

/// How the assembly reaches each bus's wire. Empty members open the real transport (a
/// SocketCAN socket on the bus's interface); tests and tools give in-process ones instead, so
/// the whole assembly (config → buses, groups, laws) runs without hardware. Set-up only.
struct Transports {
  std::function<std::unique_ptr<drivers::canopen::CanPort>(const config::BusConfig&)> can_port;
  std::function<std::unique_ptr<drivers::ethercat::EcatPort>(const config::BusConfig&)> ecat_port;
  /// The loop's clock, steered by an EtherCAT bus to its segment's reference clock (null: the
  /// bus measures its phase error only). The loop must sleep on this clock.
  rt::SteeredClock* ethercat_time_base = nullptr;
};

}  // namespace motion::daemon
