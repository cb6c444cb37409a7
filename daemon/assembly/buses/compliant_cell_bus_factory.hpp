#pragma once

#include <memory>

#include "config/config.hpp"
#include "control/compliant/compliant_scenario.hpp"
#include "drivers/bus.hpp"

namespace motion::daemon {

/// The compliant-sensor cell the study states (control::default_scenario(): its gantry, mount,
/// tool, servo and sensor), its servo's interface at rt.period_us, its flange at the axes'
/// initial positions, and the bus environment's plane, if any, as the object. Set-up only.
std::unique_ptr<drivers::Bus> make_compliant_cell_bus(const config::Config& config, const config::BusConfig& bus);

/// The cell's stated parameters (what the bus simulates and the law's geometry knows).
control::CompliantScenario compliant_cell();

}  // namespace motion::daemon
