#include "daemon/assembly/config_checks.hpp"

#include "daemon/assembly/buses/canopen_bus_factory.hpp"
#include "daemon/assembly/buses/ethercat_bus_factory.hpp"
#include "daemon/assembly/compliant_checks.hpp"
#include "daemon/assembly/group_model.hpp"
#include "daemon/assembly/impedance_checks.hpp"
#include "daemon/assembly/robot_checks.hpp"

namespace motion::daemon {

std::vector<config::ExtraCheck> config_checks() {
  return {check_canopen_buses, check_ethercat_buses, check_robot_files, check_group_models, check_program_circle,
          check_environments, check_impedance, check_compliant};
}

}  // namespace motion::daemon
