#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace motion::config {

/// One problem in a config, pinned to where it is: `file:line:column: key: reason`.
/// Lines and columns are 1-based, as editors show them; line 0 means the error is about the
/// file as a whole (it cannot be read) and is shown as `file: reason`.
struct ConfigError {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;     ///< dotted path, e.g. "axes[1].torque_limit_nm"
  std::string reason;  ///< what is wrong, and a suggestion where one helps
  std::string to_string() const;
};

/// Thrown by the loader with every error found, not only the first.
class ConfigException : public std::runtime_error {
 public:
  explicit ConfigException(std::vector<ConfigError> errors);
  const std::vector<ConfigError>& errors() const noexcept { return errors_; }

 private:
  std::vector<ConfigError> errors_;
};

}  // namespace motion::config
