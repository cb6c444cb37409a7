#include "control/kinematics/hexa_geometry.hpp"

#include <cmath>

namespace motion::control {

ParameterProblem hexa_geometry_problem(const HexaGeometry& g) {
  constexpr double kPi = 3.14159265358979323846;
  const struct {
    const char* key;
    double value;
  } values[] = {{"base_radius_m", g.base_radius_m},
                {"base_half_angle_rad", g.base_half_angle_rad},
                {"platform_radius_m", g.platform_radius_m},
                {"platform_half_angle_rad", g.platform_half_angle_rad},
                {"upper_arm_m", g.upper_arm_m},
                {"forearm_m", g.forearm_m},
                {"joint_min_rad", g.joint_min_rad},
                {"joint_max_rad", g.joint_max_rad},
                {"singularity_threshold", g.singularity_threshold},
                {"fk_tolerance_m", g.fk_tolerance_m}};
  for (const auto& v : values) {
    if (!std::isfinite(v.value)) return {v.key, "must be finite"};
  }
  if (g.base_radius_m <= 0.0) return {"base_radius_m", "must be positive"};
  if (g.platform_radius_m <= 0.0) return {"platform_radius_m", "must be positive"};
  if (g.upper_arm_m <= 0.0) return {"upper_arm_m", "must be positive"};
  if (g.forearm_m <= 0.0) return {"forearm_m", "must be positive"};
  if (g.base_half_angle_rad < 0.0 || g.base_half_angle_rad >= kPi / 3.0) return {"base_half_angle_rad", "must be in [0, pi/3)"};
  if (g.platform_half_angle_rad < 0.0 || g.platform_half_angle_rad >= kPi / 3.0) {
    return {"platform_half_angle_rad", "must be in [0, pi/3)"};
  }
  if (std::abs(g.base_half_angle_rad - g.platform_half_angle_rad) < 1e-3) {
    return {"platform_half_angle_rad", "must differ from base_half_angle_rad, or the platform cannot resist turning"};
  }
  // Home pose (θ = 0, platform level under the centre): each forearm spans the horizontal gap
  // between elbow and platform joint, which it must exceed.
  const double elbow_r = g.base_radius_m + g.upper_arm_m;
  const double gap2 = elbow_r * elbow_r + g.platform_radius_m * g.platform_radius_m -
                      2.0 * elbow_r * g.platform_radius_m * std::cos(g.platform_half_angle_rad - g.base_half_angle_rad);
  if (g.forearm_m * g.forearm_m <= gap2) return {"forearm_m", "too short for the home pose (upper arms horizontal)"};
  if (g.joint_min_rad <= -kPi) return {"joint_min_rad", "must be greater than -pi"};
  if (g.joint_max_rad >= kPi) return {"joint_max_rad", "must be less than pi"};
  if (g.joint_min_rad >= g.joint_max_rad) return {"joint_max_rad", "must be greater than joint_min_rad"};
  if (g.singularity_threshold <= 0.0 || g.singularity_threshold >= 1.0) return {"singularity_threshold", "must be in (0, 1)"};
  if (g.fk_max_iterations < 1 || g.fk_max_iterations > 1000) return {"fk_max_iterations", "must be in 1..1000"};
  if (g.fk_tolerance_m <= 0.0) return {"fk_tolerance_m", "must be positive"};
  return {};
}

}  // namespace motion::control
