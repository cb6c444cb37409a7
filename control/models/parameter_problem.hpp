#pragma once

#include <string>

namespace motion::control {

/// Why a set of robot parameters cannot be built, naming the parameter at fault so that a
/// loader can point at its line. An empty `key` means no problem.
struct ParameterProblem {
  std::string key;
  std::string what;
  explicit operator bool() const noexcept { return !key.empty(); }
};

}  // namespace motion::control
