#pragma once

#include <vector>

#include "config/loader.hpp"

namespace motion::daemon {

/// The checks the daemon adds to the config loader's own: the ones that need the drivers' rules
/// (CANopen mappings and bus load) or the robot files (their kind, a program circle's reach).
/// Every load of a config for motiond passes these; each runs only if those before it passed.
std::vector<config::ExtraCheck> config_checks();

}  // namespace motion::daemon
