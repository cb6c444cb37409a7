#include "daemon/assembly/plant_factory.hpp"

#include <stdexcept>

namespace motion::daemon {

std::unique_ptr<control::Plant> make_plant(const config::Config& config, const config::BusConfig& bus,
                                           const control::JointFriction& friction) {
  switch (bus.plant) {
    case config::PlantKind::kRigid2Link: return make_rigid_2link_plant(friction);
    case config::PlantKind::kFlexible2Link: return make_flexible_2link_plant(bus);
    case config::PlantKind::kChain: return make_chain_plant(config, bus, friction);
    case config::PlantKind::kDelta3: return make_delta3_plant(config, bus, friction);
    case config::PlantKind::kCompliantGantry:
      throw std::runtime_error("bus '" + bus.name + "': the compliant gantry is built with its bus (servo and sensor)");
  }
  throw std::runtime_error("bus '" + bus.name + "': unknown plant");
}

std::unique_ptr<control::DynamicsModel> make_model(const config::Config& config, const config::BusConfig& bus) {
  switch (bus.plant) {
    case config::PlantKind::kRigid2Link:
    case config::PlantKind::kFlexible2Link: return make_two_link_model();
    case config::PlantKind::kChain: return make_chain_model(config, bus);
    case config::PlantKind::kDelta3: return make_delta3_model(config, bus);
    case config::PlantKind::kCompliantGantry: return nullptr;  // its law is a position law
  }
  throw std::runtime_error("bus '" + bus.name + "': unknown plant");
}

}  // namespace motion::daemon
