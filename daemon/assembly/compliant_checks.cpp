#include "daemon/assembly/compliant_checks.hpp"

#include <string>

#include "daemon/assembly/group_model.hpp"

namespace motion::daemon {
namespace {

std::vector<config::Finding> check_buses(const config::Config& c) {
  std::vector<config::Finding> found;
  for (std::size_t i = 0; i < c.buses.size(); ++i) {
    const config::BusConfig& b = c.buses[i];
    if (b.plant != config::PlantKind::kCompliantGantry || b.backend != config::BackendKind::kSim) continue;
    const std::string bus = "buses[" + std::to_string(i) + "]";
    if (b.environment.planes.size() > 1) {
      found.push_back({bus + ".environment.planes[1]", "the compliant gantry's tool touches at most one plane"});
    }
    if (b.environment.sensor.enabled) {
      found.push_back({bus + ".environment.sensor",
                       "the compliant gantry's sensor is its compliant mount (the displacement s_a), not a force/torque sensor"});
    }
    bool driven = false;
    for (const config::GroupConfig& g : c.groups) {
      if (g.axes != b.axes) continue;
      driven = true;
    }
    if (!driven) {
      found.push_back({bus + ".axes", "a compliant gantry's axes are one group's, in order (its law is compliant_force)"});
    }
  }
  return found;
}

}  // namespace

std::vector<config::Finding> check_compliant(const config::Config& c) {
  std::vector<config::Finding> found = check_buses(c);
  for (std::size_t i = 0; i < c.groups.size(); ++i) {
    const config::GroupConfig& g = c.groups[i];
    const std::string group = "groups[" + std::to_string(i) + "]";
    const config::BusConfig* b = group_bus(c, g);
    const bool gantry = b != nullptr && b->backend == config::BackendKind::kSim && b->plant == config::PlantKind::kCompliantGantry;
    if (gantry && g.law != config::LawKind::kCompliantForce) {
      found.push_back({group + ".law", "the compliant gantry's drives are position-controlled servos: its group's law is "
                                       "compliant_force, not " + std::string(config::word_of(g.law))});
      continue;
    }
    if (g.law != config::LawKind::kCompliantForce) continue;
    if (!gantry) {
      found.push_back({group + ".law", "law compliant_force needs the group's axes to be exactly a simulated bus's with "
                                       "plant: compliant_gantry, in order"});
      continue;
    }
    try {
      (void)load_group_feedforward(c, g);
    } catch (const std::exception& e) {
      found.push_back({group + ".feedforward", e.what()});
    }
  }
  return found;
}

}  // namespace motion::daemon
