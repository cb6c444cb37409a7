#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/yaml_reader.hpp"

namespace motion::config {

/// motiond's sections: the key names, types, defaults, ranges and which keys are required.
/// Each section is one function over a MapReader, so a new section (a DDS block, CAN buses,
/// another control law) is a few lines in schema.cpp. Not RT-safe.

/// The words of log.level. The words that choose an implementation (clock, backend, plant,
/// law, mode, anti-windup) are enums with their tables in config/kinds.hpp.
namespace choices {
inline const std::vector<std::string> kLogLevels{"trace", "debug",    "info", "warn",
                                                 "error", "critical", "off"};
}  // namespace choices

/// Reads the document root into a Config, reporting every key-level problem (types, ranges,
/// unknown, duplicate and missing keys) into `diag`. Values that fail keep their defaults.
Config read_config(const YAML::Node& root, Diagnostics& diag);

/// The checks that span sections: names resolve, every axis is on exactly one bus, counts
/// agree, waypoints are within limits. Values already reported wrong are not checked again.
void cross_check(const Config& config, Diagnostics& diag);

}  // namespace motion::config
