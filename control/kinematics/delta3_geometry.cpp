#include "control/kinematics/delta3_geometry.hpp"

#include <cmath>

namespace motion::control {

ParameterProblem delta3_geometry_problem(const Delta3Geometry& g) {
  constexpr double kPi = 3.14159265358979323846;
  const struct {
    const char* key;
    double value;
  } values[] = {{"base_radius_m", g.base_radius_m},   {"platform_radius_m", g.platform_radius_m},
                {"upper_arm_m", g.upper_arm_m},       {"forearm_m", g.forearm_m},
                {"joint_min_rad", g.joint_min_rad},   {"joint_max_rad", g.joint_max_rad},
                {"singularity_threshold", g.singularity_threshold}};
  for (const auto& v : values) {
    if (!std::isfinite(v.value)) return {v.key, "must be finite"};
  }
  if (g.base_radius_m <= 0.0) return {"base_radius_m", "must be positive"};
  if (g.platform_radius_m < 0.0) return {"platform_radius_m", "must not be negative"};
  if (g.upper_arm_m <= 0.0) return {"upper_arm_m", "must be positive"};
  if (g.forearm_m <= 0.0) return {"forearm_m", "must be positive"};
  const double reach = g.base_radius_m + g.upper_arm_m - g.platform_radius_m;
  if (g.forearm_m <= reach) {
    return {"forearm_m", "must exceed base_radius_m + upper_arm_m - platform_radius_m = " + std::to_string(reach) +
                             " m, or the platform cannot hang below the base with the upper arms horizontal"};
  }
  if (g.joint_min_rad <= -kPi) return {"joint_min_rad", "must be greater than -pi"};
  if (g.joint_max_rad >= kPi) return {"joint_max_rad", "must be less than pi"};
  if (g.joint_min_rad >= g.joint_max_rad) return {"joint_max_rad", "must be greater than joint_min_rad"};
  if (g.singularity_threshold <= 0.0 || g.singularity_threshold >= 1.0) {
    return {"singularity_threshold", "must be in (0, 1)"};
  }
  return {};
}

}  // namespace motion::control
