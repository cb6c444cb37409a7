#include "control/io/yaml_loader.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "control/io/yaml_reader.hpp"
#include "control/models/model_error.hpp"

namespace motion::control {
namespace {

class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  double number_or(const YAML::Node& map, const std::string& key, double fallback, const std::string& where) const {
    const YAML::Node node = map[key];
    return node ? number(node, where + "." + key) : fallback;
  }

  Vec3 vec3(const YAML::Node& node, const std::string& where) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, where + ": expected a list of 3 numbers");
    return Vec3(number(node[0], where), number(node[1], where), number(node[2], where));
  }

  ChainJointSpec joint(const YAML::Node& node, std::size_t index) const {
    const std::string at = "joints[" + std::to_string(index) + "]";
    only_keys(node, {"name", "type", "origin", "axis", "armature", "effort_limit", "velocity_limit", "link"}, at);
    ChainJointSpec spec;
    spec.name = text(required(node, "name", at), at + ".name");
    const std::string where = "joint '" + spec.name + "'";
    const YAML::Node type = required(node, "type", where);
    const std::string type_name = text(type, where + ".type");
    if (type_name == "revolute" || type_name == "continuous") {
      spec.type = JointType::kRevolute;
    } else if (type_name == "prismatic") {
      spec.type = JointType::kPrismatic;
    } else {
      fail(type, where + ".type: expected revolute, continuous or prismatic, got '" + type_name + "'");
    }
    if (const YAML::Node origin = node["origin"]) {
      only_keys(origin, {"xyz", "rpy"}, where + ".origin");
      if (origin["xyz"]) spec.origin_xyz_m = vec3(origin["xyz"], where + ".origin.xyz");
      if (origin["rpy"]) spec.origin_rpy_rad = vec3(origin["rpy"], where + ".origin.rpy");
    }
    const YAML::Node axis = required(node, "axis", where);
    spec.axis = vec3(axis, where + ".axis");
    if (spec.axis.norm() < 1e-12) fail(axis, where + ".axis: axis has zero length");
    spec.armature_kgm2 = number_or(node, "armature", 0.0, where);
    if (spec.armature_kgm2 < 0.0) fail(node["armature"], where + ".armature: must be non-negative");
    spec.effort_limit = number_or(node, "effort_limit", 0.0, where);
    spec.velocity_limit = number_or(node, "velocity_limit", 0.0, where);

    const YAML::Node link = required(node, "link", where);
    only_keys(link, {"name", "mass", "com", "inertia"}, where + ".link");
    spec.link_name = text(required(link, "name", where + ".link"), where + ".link.name");
    const std::string lwhere = "link '" + spec.link_name + "'";
    const YAML::Node mass = required(link, "mass", lwhere);
    spec.link.mass_kg = number(mass, lwhere + ".mass");
    if (spec.link.mass_kg <= 0.0) fail(mass, lwhere + ".mass: must be positive");
    if (link["com"]) spec.link.com_m = vec3(link["com"], lwhere + ".com");
    const YAML::Node inertia = required(link, "inertia", lwhere);
    only_keys(inertia, {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}, lwhere + ".inertia");
    const double ixx = number(required(inertia, "ixx", lwhere + ".inertia"), lwhere + ".inertia.ixx");
    const double iyy = number(required(inertia, "iyy", lwhere + ".inertia"), lwhere + ".inertia.iyy");
    const double izz = number(required(inertia, "izz", lwhere + ".inertia"), lwhere + ".inertia.izz");
    const double ixy = number_or(inertia, "ixy", 0.0, lwhere + ".inertia");
    const double ixz = number_or(inertia, "ixz", 0.0, lwhere + ".inertia");
    const double iyz = number_or(inertia, "iyz", 0.0, lwhere + ".inertia");
    spec.link.inertia_kgm2 << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    try {
      validate_inertia(spec.link, lwhere);
    } catch (const ModelError& e) {
      fail(inertia, e.what());
    }
    return spec;
  }

  ChainModel model(const YAML::Node& root) const {
    if (const YAML::Node kind = root.IsMap() ? root["kind"] : YAML::Node()) {
      fail(kind, "kind: '" + (kind.IsScalar() ? kind.as<std::string>() : std::string("?")) +
                     "' is not a serial chain (a chain's file has no kind; 'kind: delta3' is the delta-3's)");
    }
    only_keys(root, {"name", "gravity", "joints"}, "model");
    const std::string name = root["name"] ? text(root["name"], "name") : std::string("chain");
    const Vec3 gravity = root["gravity"] ? vec3(root["gravity"], "gravity") : Vec3(0.0, 0.0, -9.81);
    const YAML::Node joints = required(root, "joints", "model");
    if (!joints.IsSequence()) fail(joints, "joints: expected a list");
    std::vector<ChainJointSpec> specs;
    for (std::size_t i = 0; i < joints.size(); ++i) specs.push_back(joint(joints[i], i));
    return ChainModel(name, specs, gravity, source());
  }
};

}  // namespace

ChainModel load_chain_yaml_string(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ModelError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": " + e.msg);
  }
  return Reader(source).model(root);
}

ChainModel load_chain_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open model file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_chain_yaml_string(text.str(), path);
}

}  // namespace motion::control
