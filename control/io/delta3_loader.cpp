#include "control/io/delta3_loader.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "control/io/yaml_reader.hpp"
#include "control/models/model_error.hpp"

namespace motion::control {
namespace {

const std::set<std::string> kKeys = {
    "kind",           "name",           "base_radius_m",         "platform_radius_m", "upper_arm_m",
    "forearm_m",      "joint_min_rad",  "joint_max_rad",         "singularity_threshold", "upper_arm_mass_kg",
    "upper_arm_com_m", "upper_arm_inertia_kgm2", "forearm_mass_kg", "forearm_elbow_share", "platform_mass_kg",
    "payload_kg",     "gravity_m_s2",   "effort_limit_nm",       "friction"};
const std::set<std::string> kFrictionKeys = {"viscous_nm_s", "coulomb_nm", "static_nm", "stribeck_velocity_rad_s",
                                             "smoothing_rad_s"};

class Reader : public YamlReader {
 public:
  Reader(std::string source, YAML::Node root) : YamlReader(std::move(source)), root_(std::move(root)) {}

  /// The node that holds `key` (its value), or the root when the key is absent.
  YAML::Node at(const std::string& key) const {
    const YAML::Node n = root_[key];
    return n ? n : root_;
  }

  double required(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, "missing key '" + key + "'");
    return number(n, key);
  }

  double optional(const YAML::Node& map, const std::string& key, double fallback) const {
    const YAML::Node n = map[key];
    return n ? number(n, key) : fallback;
  }

  Delta3Robot robot() const {
    // What the file is comes first: a file of another kind fails at its kind, not at a key.
    const YAML::Node kind = root_["kind"];
    if (!kind) fail(root_, "missing key 'kind' (expected 'kind: delta3'; a serial chain's file has none)");
    if (!kind.IsScalar() || kind.as<std::string>() != "delta3") fail(kind, "kind: expected 'delta3'");
    only_keys(root_, kKeys, "delta3 robot");
    Delta3Robot r;
    if (const YAML::Node name = root_["name"]) {
      if (!name.IsScalar()) fail(name, "name: expected a string");
      r.name = name.as<std::string>();
    }
    Delta3Geometry& g = r.geometry;
    g.base_radius_m = required(root_, "base_radius_m");
    g.platform_radius_m = required(root_, "platform_radius_m");
    g.upper_arm_m = required(root_, "upper_arm_m");
    g.forearm_m = required(root_, "forearm_m");
    g.joint_min_rad = optional(root_, "joint_min_rad", g.joint_min_rad);
    g.joint_max_rad = optional(root_, "joint_max_rad", g.joint_max_rad);
    g.singularity_threshold = optional(root_, "singularity_threshold", g.singularity_threshold);
    if (const ParameterProblem p = delta3_geometry_problem(g)) fail(at(p.key), p.key + ": " + p.what);

    Delta3Inertia& m = r.inertia;
    m.upper_arm_mass_kg = required(root_, "upper_arm_mass_kg");
    m.upper_arm_com_m = required(root_, "upper_arm_com_m");
    m.upper_arm_inertia_kgm2 = required(root_, "upper_arm_inertia_kgm2");
    m.forearm_mass_kg = required(root_, "forearm_mass_kg");
    m.forearm_elbow_share = optional(root_, "forearm_elbow_share", m.forearm_elbow_share);
    m.platform_mass_kg = required(root_, "platform_mass_kg");
    m.payload_kg = optional(root_, "payload_kg", 0.0);
    m.gravity_m_s2 = optional(root_, "gravity_m_s2", m.gravity_m_s2);
    if (const ParameterProblem p = delta3_inertia_problem(m)) fail(at(p.key), p.key + ": " + p.what);

    const YAML::Node effort = root_["effort_limit_nm"];
    r.effort_limit_nm = required(root_, "effort_limit_nm");
    if (r.effort_limit_nm <= 0.0) fail(effort, "effort_limit_nm: must be positive");

    if (const YAML::Node f = root_["friction"]) {
      only_keys(f, kFrictionKeys, "friction");
      FrictionParams& fp = r.joint_friction;
      fp.viscous_nm_s = optional(f, "viscous_nm_s", 0.0);
      fp.coulomb_nm = optional(f, "coulomb_nm", 0.0);
      fp.static_nm = optional(f, "static_nm", 0.0);
      fp.stribeck_velocity_rad_s = optional(f, "stribeck_velocity_rad_s", fp.stribeck_velocity_rad_s);
      fp.smoothing_rad_s = optional(f, "smoothing_rad_s", fp.smoothing_rad_s);
      if (!fp.valid()) fail(f, "friction: coefficients must not be negative, velocities must be positive");
    }
    return r;
  }

 private:
  YAML::Node root_;
};

}  // namespace

Delta3Robot load_delta3_robot_string(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ModelError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " +
                     e.msg);
  }
  if (!root.IsMap()) throw ModelError(source + ": expected a mapping with 'kind: delta3'");
  return Reader(source, root).robot();
}

Delta3Robot load_delta3_robot(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open robot file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_delta3_robot_string(text.str(), path);
}

}  // namespace motion::control
