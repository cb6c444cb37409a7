#include "daemon/assembly/config_checks.hpp"

#include "daemon/assembly/canopen_factory.hpp"

namespace motion::daemon {

std::vector<config::ExtraCheck> config_checks() { return {check_canopen_buses}; }

}  // namespace motion::daemon
