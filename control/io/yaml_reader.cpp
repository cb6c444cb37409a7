#include "control/io/yaml_reader.hpp"

#include <cmath>
#include <sstream>

#include "control/models/model_error.hpp"

namespace motion::control {

void YamlReader::fail(const YAML::Node& node, const std::string& what) const {
  std::ostringstream os;
  os << source_;
  if (node.Mark().line >= 0) os << ':' << node.Mark().line + 1 << ':' << node.Mark().column + 1;
  os << ": " << what;
  throw ModelError(os.str());
}

void YamlReader::only_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) const {
  if (!map.IsMap()) fail(map, where + ": expected a mapping");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (allowed.count(key) == 0) fail(kv.first, where + ": unknown key '" + key + "'");
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key, const std::string& where) const {
  const YAML::Node node = map[key];
  if (!node) fail(map, where + ": missing key '" + key + "'");
  return node;
}

double YamlReader::number(const YAML::Node& node, const std::string& where) const {
  if (!node.IsScalar()) fail(node, where + ": expected a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, where + ": expected a number");
  }
  if (!std::isfinite(v)) fail(node, where + ": must be finite");
  return v;
}

long long YamlReader::integer(const YAML::Node& node, const std::string& where) const {
  try {
    return node.as<long long>();
  } catch (const YAML::Exception&) {
    fail(node, where + ": expected an integer");
  }
}

std::string YamlReader::text(const YAML::Node& node, const std::string& where) const {
  if (!node.IsScalar()) fail(node, where + ": expected a string");
  return node.as<std::string>();
}

}  // namespace motion::control
