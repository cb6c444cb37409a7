#include "config/errors.hpp"

namespace motion::config {
namespace {

std::string join(const std::vector<ConfigError>& errors) {
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += '\n';
    out += e.to_string();
  }
  return out;
}

}  // namespace

std::string ConfigError::to_string() const {
  std::string out = file + ":";
  if (line > 0) out += std::to_string(line) + ":" + std::to_string(column) + ":";
  out += ' ';
  if (!key.empty()) out += key + ": ";
  return out + reason;
}

ConfigException::ConfigException(std::vector<ConfigError> errors)
    : std::runtime_error(join(errors)), errors_(std::move(errors)) {}

}  // namespace motion::config
