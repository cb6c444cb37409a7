#include "daemon/assembly/group_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "control/models/chain_dynamics.hpp"
#include "control/models/delta3_rigid_model.hpp"
#include "control/models/independent_axes.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/plant_factory.hpp"

namespace motion::daemon {
namespace {

std::string owner_of(const config::GroupConfig& g) { return "group '" + g.name + "': model"; }

const char* type_word(control::JointType t) { return t == control::JointType::kPrismatic ? "prismatic" : "revolute"; }

std::unique_ptr<control::DynamicsModel> own_model(const config::Config& c, const config::GroupConfig& g,
                                                  const config::BusConfig& b) {
  if (b.plant == config::PlantKind::kDelta3) {
    const control::Delta3Robot robot = load_delta3_file(c, g.model, owner_of(g));
    return std::make_unique<control::Delta3RigidModel>(robot.geometry, robot.inertia);
  }
  return std::make_unique<control::ChainDynamics>(load_chain_file(c, g.model, owner_of(g)));
}

/// Why the model's joints do not fit the plant's; empty when they do.
std::string joint_mismatch(const config::Config& c, const config::GroupConfig& g, const config::BusConfig& b,
                           const control::ChainModel& model) {
  const std::string file = "'" + g.model + "'";
  if (static_cast<std::size_t>(model.dof()) != g.axes.size()) {
    return file + " has " + std::to_string(model.dof()) + " joints; the group has " + std::to_string(g.axes.size()) +
           " axes";
  }
  const bool two_link = b.backend == config::BackendKind::kSim &&
                        (b.plant == config::PlantKind::kRigid2Link || b.plant == config::PlantKind::kFlexible2Link);
  for (Eigen::Index i = 0; two_link && i < model.dof(); ++i) {
    if (model.type(i) != control::JointType::kRevolute) {
      return file + ": joint '" + model.spec(i).name + "' is prismatic; the two-link plant's joints are revolute";
    }
  }
  if (b.plant != config::PlantKind::kChain) return {};
  std::optional<control::ChainModel> plant;
  try {
    plant.emplace(load_robot(c, b));
  } catch (const std::exception&) {
    return {};  // the bus's own robot key reports it
  }
  if (plant->dof() != model.dof()) {
    return file + " has " + std::to_string(model.dof()) + " joints; the plant's robot '" + b.robot + "' has " +
           std::to_string(plant->dof());
  }
  for (Eigen::Index i = 0; i < model.dof(); ++i) {
    const auto& m = model.spec(i);
    const auto& p = plant->spec(i);
    if (m.name != p.name || m.type != p.type) {
      return "joint " + std::to_string(i + 1) + " is '" + m.name + "' (" + type_word(m.type) + ") in " + file +
             " but '" + p.name + "' (" + type_word(p.type) + ") in the plant's robot '" + b.robot + "'";
    }
  }
  return {};
}

}  // namespace

const config::BusConfig* group_bus(const config::Config& c, const config::GroupConfig& g) {
  const auto it = std::find_if(c.buses.begin(), c.buses.end(), [&g](const auto& b) { return b.axes == g.axes; });
  return it == c.buses.end() ? nullptr : &*it;
}

std::string model_file(const config::Config& c, const config::GroupConfig& g) {
  if (!g.model.empty()) return g.model;
  const config::BusConfig* b = group_bus(c, g);
  return b != nullptr && config::plant_has_robot(b->plant) ? b->robot : std::string{};
}

std::unique_ptr<control::DynamicsModel> group_model(const config::Config& c, const config::GroupConfig& g) {
  if (!g.model.empty()) {
    const config::BusConfig* b = group_bus(c, g);
    return b == nullptr ? nullptr : own_model(c, g, *b);
  }
  for (const auto& b : c.buses) {
    if (std::find(b.axes.begin(), b.axes.end(), g.axes.front()) == b.axes.end()) continue;
    if (b.backend == config::BackendKind::kSim || config::plant_has_robot(b.plant)) {
      return b.axes == g.axes ? make_model(c, b) : nullptr;
    }
    std::vector<double> inertia;
    for (const auto& name : g.axes) {
      const config::AxisConfig& a = find_axis(c, name);
      if (a.inertia_kgm2 <= 0.0) return nullptr;
      inertia.push_back(a.inertia_kgm2);
    }
    return std::make_unique<control::IndependentAxes>(inertia);
  }
  return nullptr;
}

std::optional<control::JointFriction> model_friction(const config::Config& c, const config::GroupConfig& g) {
  const config::BusConfig* b = group_bus(c, g);
  if (g.model.empty() || b == nullptr || b->plant == config::PlantKind::kDelta3) return std::nullopt;
  const control::ChainModel chain = load_chain_file(c, g.model, owner_of(g));
  control::JointFriction f;
  for (Eigen::Index i = 0; i < chain.dof(); ++i) f.joint[i] = chain.spec(i).friction;
  return f;
}

std::vector<config::Finding> check_group_models(const config::Config& c) {
  std::vector<config::Finding> found;
  for (std::size_t i = 0; i < c.groups.size(); ++i) {
    const config::GroupConfig& g = c.groups[i];
    if (g.model.empty()) continue;
    const std::string key = "groups[" + std::to_string(i) + "].model";
    const config::BusConfig* b = group_bus(c, g);
    if (b == nullptr) {
      found.push_back({key, "a model needs the group's axes to be exactly one bus's axes, in order"});
      continue;
    }
    try {
      if (b->plant == config::PlantKind::kDelta3) {
        (void)load_delta3_file(c, g.model, owner_of(g));
        continue;
      }
      const std::string mismatch = joint_mismatch(c, g, *b, load_chain_file(c, g.model, owner_of(g)));
      if (!mismatch.empty()) found.push_back({key, owner_of(g) + ": " + mismatch});
    } catch (const std::exception& e) {
      found.push_back({key, e.what()});
    }
  }
  return found;
}

}  // namespace motion::daemon
