#pragma once

#include <stdexcept>
#include <string>

namespace motion::ident {

/// Thrown when data cannot give a trustworthy model (too short, poorly excited, joints that do
/// not match the robot); the message says why, with the figure that decided it.
class IdentificationError : public std::runtime_error {
 public:
  explicit IdentificationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace motion::ident
