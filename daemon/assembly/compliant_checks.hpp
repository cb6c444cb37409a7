#pragma once

#include <vector>

#include "config/config.hpp"
#include "config/loader.hpp"
#include "control/compliant/learned_feedforward.hpp"

namespace motion::daemon {

/// The group's learned feedforward file (relative to the config), refused — ModelError with
/// the file's own line and column — when malformed or learned for another robot, axis order or
/// period than the group's (control/io/feedforward_file.hpp). Set-up only.
control::LearnedFeedforward load_group_feedforward(const config::Config& config, const config::GroupConfig& group);

/// The loader's check of the compliant-sensor cell: a compliant_gantry bus is a simulated bus of
/// 3 axes whose group runs law compliant_force (its drives take positions; no torque law has a
/// drive to act on), with at most one plane and no force/torque sensor (its sensor is the
/// mount's); law compliant_force is a compliant gantry's, and its `feedforward` file loads and
/// matches the group's axes and rt.period_us — reported at the group's `feedforward` key.
std::vector<config::Finding> check_compliant(const config::Config& config);

}  // namespace motion::daemon
