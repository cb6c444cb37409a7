#include "control/models/chain_match.hpp"

#include "control/models/model_error.hpp"

namespace motion::control {

namespace {
const char* type_name(JointType t) { return t == JointType::kPrismatic ? "prismatic" : "revolute"; }
}  // namespace

void require_same_joints(const ChainModel& plant, const std::string& plant_source, const ChainModel& model,
                         const std::string& model_source) {
  if (plant.dof() != model.dof()) {
    throw ModelError(model_source + ": has " + std::to_string(model.dof()) + " movable joints, " + plant_source + " has " +
                     std::to_string(plant.dof()));
  }
  for (Eigen::Index i = 0; i < plant.dof(); ++i) {
    const ChainJointSpec& a = plant.spec(i);
    const ChainJointSpec& b = model.spec(i);
    if (a.name != b.name) {
      throw ModelError(model_source + ": joint " + std::to_string(i + 1) + " is '" + b.name + "', in " + plant_source + " '" +
                       a.name + "'");
    }
    if (a.type != b.type) {
      throw ModelError(model_source + ": joint '" + b.name + "' is " + type_name(b.type) + ", in " + plant_source + " " +
                       type_name(a.type));
    }
  }
}

}  // namespace motion::control
