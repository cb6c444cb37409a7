#pragma once

#include "config/config.hpp"
#include "daemon/service/supervisor.hpp"

namespace motion::daemon {

/// Names of groups, buses and their axes from the config, for logs that report by index.
Naming make_naming(const config::Config& config);

}  // namespace motion::daemon
