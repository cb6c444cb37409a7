#pragma once

#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

namespace motion::control {

/// The checks every robot and filter file shares: each failure is a ModelError that names
/// `source:line:column` of the offending node and says what was expected. Set-up code only.
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const;
  /// `map` is a mapping whose keys are all in `allowed`.
  void only_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) const;
  /// map[key], which must be there.
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& where) const;
  /// A finite number.
  double number(const YAML::Node& node, const std::string& where) const;
  long long integer(const YAML::Node& node, const std::string& where) const;
  std::string text(const YAML::Node& node, const std::string& where) const;

  const std::string& source() const noexcept { return source_; }

 private:
  std::string source_;
};

}  // namespace motion::control
