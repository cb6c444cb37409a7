#pragma once

#include <memory>

#include "config/config.hpp"
#include "daemon/cycle/axis_group.hpp"
#include "daemon/cycle/group_params.hpp"

namespace motion::daemon {

/// Group `index` of the config as the cycle takes it: each axis's limits and drive mode, the
/// staleness rule of its bus, the program when it runs this group. Set-up only; throws
/// std::runtime_error for a group the cycle cannot hold.
GroupParams group_params(const config::Config& config, std::size_t index);

/// The group with every prepared law (prepared_laws), not yet bound to a process image.
std::unique_ptr<AxisGroup> make_group(const config::Config& config, std::size_t index);

}  // namespace motion::daemon
