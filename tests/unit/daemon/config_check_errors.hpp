#pragma once

#include <string>
#include <vector>

#include "config/loader.hpp"
#include "daemon/assembly/config_checks.hpp"

namespace motion::daemon::test {

/// The errors the loader, with the daemon's own checks, finds in `yaml` read as `name` (none
/// when it loads).
inline std::vector<config::ConfigError> config_errors(const std::string& yaml, const std::string& name = "t.yaml") {
  try {
    (void)config::load_string(yaml, name, config_checks());
  } catch (const config::ConfigException& e) {
    return e.errors();
  }
  return {};
}

}  // namespace motion::daemon::test
