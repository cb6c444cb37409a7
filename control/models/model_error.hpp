#pragma once

#include <stdexcept>
#include <string>

namespace motion::control {

/// Thrown by set-up code (model construction, loaders, law configuration) with a message that
/// names the source file and the offending element. Never thrown on the RT path.
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace motion::control
