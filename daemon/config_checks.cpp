#include "daemon/config_checks.hpp"

#include "daemon/canopen_factory.hpp"

namespace motion::daemon {

std::vector<config::ExtraCheck> config_checks() { return {check_canopen_buses}; }

}  // namespace motion::daemon
