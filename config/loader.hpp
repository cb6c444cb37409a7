#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config.hpp"
#include "config/errors.hpp"

namespace motion::config {

/// Loading and validating motiond's YAML config. All of it runs before the loop starts and
/// none of it is RT-safe. Every function throws ConfigException carrying every error found,
/// each as `file:line:column: key: reason` (1-based), in source order. A YAML syntax error
/// stops the parser, so it is reported alone; all other errors are collected together.

/// A problem found by a check that needs more than this library knows (the CANopen mapping rules
/// live in drivers/): the key it is about, and why. The loader reports it at that key's place.
struct Finding {
  std::string key;     ///< dotted path, e.g. "axes[1].can.rpdos[0]"
  std::string reason;
};
/// Runs on a config that passed every check of its own.
using ExtraCheck = std::function<std::vector<Finding>(const Config&)>;

/// Reads and validates the file at `path`; errors name `path` as given. A file that cannot be
/// read is one error without line and column ("path: cannot read: No such file or directory").
Config load_file(const std::string& path, const std::vector<ExtraCheck>& extra = {});

/// Validates `yaml`; errors and Config::source name `source_name`.
Config load_string(std::string_view yaml, const std::string& source_name,
                   const std::vector<ExtraCheck>& extra = {});

/// config/motiond.yaml as it was at build time, byte for byte (for --print-default-config).
std::string_view embedded_default_yaml();

/// The source name of the embedded default in errors and in Config::source.
inline constexpr std::string_view kEmbeddedSourceName = "<embedded default>";

/// load_string(embedded_default_yaml(), "<embedded default>", extra).
Config load_embedded_default(const std::vector<ExtraCheck>& extra = {});

}  // namespace motion::config
