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

/// The words each choice accepts. Extend these lists when a new backend or law arrives; the
/// loader then accepts it, and the daemon must map it to an implementation.
namespace choices {
inline const std::vector<std::string> kClocks{"real", "sim"};
inline const std::vector<std::string> kLogLevels{"trace", "debug",    "info", "warn",
                                                 "error", "critical", "off"};
inline const std::vector<std::string> kBackends{"sim", "canopen"};
inline const std::vector<std::string> kCanModes{"csp", "csv", "cst"};
inline const std::vector<std::string> kLaws{"pid", "ctc", "robust_ctc", "adaptive_ctc"};
inline const std::vector<std::string> kAntiWindup{"none", "conditional", "back_calculation"};
}  // namespace choices

/// A simulated plant and the number of joints it has; a bus on it must list that many axes.
/// joints = 0: the robot file decides (checked when the daemon loads it).
struct PlantKind {
  std::string name;
  std::size_t joints;
};
const std::vector<PlantKind>& plant_kinds();

/// Reads the document root into a Config, reporting every key-level problem (types, ranges,
/// unknown, duplicate and missing keys) into `diag`. Values that fail keep their defaults.
Config read_config(const YAML::Node& root, Diagnostics& diag);

/// The checks that span sections: names resolve, every axis is on exactly one bus, counts
/// agree, waypoints are within limits. Values already reported wrong are not checked again.
void cross_check(const Config& config, Diagnostics& diag);

}  // namespace motion::config
