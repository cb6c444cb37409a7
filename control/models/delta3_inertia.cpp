#include "control/models/delta3_inertia.hpp"

#include <cmath>

namespace motion::control {

ParameterProblem delta3_inertia_problem(const Delta3Inertia& p) {
  const struct {
    const char* key;
    double value;
  } values[] = {{"upper_arm_mass_kg", p.upper_arm_mass_kg},
                {"upper_arm_com_m", p.upper_arm_com_m},
                {"upper_arm_inertia_kgm2", p.upper_arm_inertia_kgm2},
                {"forearm_mass_kg", p.forearm_mass_kg},
                {"forearm_elbow_share", p.forearm_elbow_share},
                {"platform_mass_kg", p.platform_mass_kg},
                {"payload_kg", p.payload_kg},
                {"gravity_m_s2", p.gravity_m_s2}};
  for (const auto& v : values) {
    if (!std::isfinite(v.value)) return {v.key, "must be finite"};
  }
  for (const auto& v : values) {
    if (v.value < 0.0 && std::string(v.key) != "upper_arm_com_m") return {v.key, "must not be negative"};
  }
  if (p.upper_arm_inertia_kgm2 <= 0.0) return {"upper_arm_inertia_kgm2", "must be positive"};
  // Parallel-axis theorem: the inertia about the shoulder is at least that of the mass at its centre.
  if (p.upper_arm_inertia_kgm2 < p.upper_arm_mass_kg * p.upper_arm_com_m * p.upper_arm_com_m * (1.0 - 1e-12)) {
    return {"upper_arm_inertia_kgm2",
            "must be at least upper_arm_mass_kg * upper_arm_com_m^2 = " +
                std::to_string(p.upper_arm_mass_kg * p.upper_arm_com_m * p.upper_arm_com_m) + " kg m^2 (parallel-axis theorem)"};
  }
  if (p.forearm_elbow_share > 1.0) return {"forearm_elbow_share", "must be in [0, 1]"};
  return {};
}

}  // namespace motion::control
