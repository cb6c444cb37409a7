#include "control/kinematics/kinematics.hpp"

namespace motion::control {

const char* to_string(KinematicsStatus status) noexcept {
  switch (status) {
    case KinematicsStatus::kOk: return "ok";
    case KinematicsStatus::kUnreachable: return "out of reach";
    case KinematicsStatus::kSingular: return "at or near a singular pose";
    case KinematicsStatus::kOutsideLimits: return "outside the joint limits";
    case KinematicsStatus::kNoConvergence: return "the solver did not converge";
    case KinematicsStatus::kNonFinite: return "non-finite input";
  }
  return "unknown";
}

}  // namespace motion::control
