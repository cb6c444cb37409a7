#include "control/flexible/flexible_plant.hpp"
#include "daemon/assembly/plant_factory.hpp"

namespace motion::daemon {

std::unique_ptr<control::Plant> make_flexible_2link_plant(const config::BusConfig& bus) {
  control::ElasticArmParams params;
  params.k1 = bus.joint_stiffness_nm_rad;
  params.k2 = bus.joint_stiffness_nm_rad;
  return std::make_unique<control::FlexibleTwoLinkPlant>(params);
}

}  // namespace motion::daemon
