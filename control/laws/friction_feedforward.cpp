#include "control/laws/friction_feedforward.hpp"

#include <stdexcept>
#include <string>

namespace motion::control {

void validate_friction_feedforward(const FrictionFeedforwardConfig& config, Eigen::Index n, const char* law) {
  if (!config.enabled) return;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!config.friction.joint[i].valid()) {
      throw std::invalid_argument(std::string(law) + ": axis " + std::to_string(i) +
                                  ": friction parameters must be non-negative with positive velocity scales");
    }
  }
}

}  // namespace motion::control
