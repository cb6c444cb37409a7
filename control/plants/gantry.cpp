#include "control/plants/gantry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace motion::control {

void validate(const GantryParams& params) {
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(params.moving_mass_kg[i]) && params.moving_mass_kg[i] > 0.0)) {
      throw std::invalid_argument("gantry: moving_mass_kg[" + std::to_string(i) + "] must be > 0");
    }
    if (!params.friction.joint[i].valid()) {
      throw std::invalid_argument("gantry: friction of axis " + std::to_string(i) + " is invalid");
    }
  }
  if (!std::isfinite(params.gravity_m_s2)) throw std::invalid_argument("gantry: gravity_m_s2 must be finite");
}

Vec3 gantry_acceleration(const GantryParams& params, const Vec3& qd_m_s, const Vec3& motor_force_n,
                         const Vec3& flange_force_n) noexcept {
  Vec3 qdd;
  for (int i = 0; i < 3; ++i) {
    const double weight = i == 2 ? params.moving_mass_kg[2] * params.gravity_m_s2 : 0.0;
    qdd[i] = (motor_force_n[i] + flange_force_n[i] - params.friction.joint[i].torque(qd_m_s[i]) - weight) /
             params.moving_mass_kg[i];
  }
  return qdd;
}

double gantry_energy(const GantryParams& params, const Vec3& q_m, const Vec3& qd_m_s) noexcept {
  double kinetic = 0.0;
  for (int i = 0; i < 3; ++i) kinetic += 0.5 * params.moving_mass_kg[i] * qd_m_s[i] * qd_m_s[i];
  return kinetic + params.moving_mass_kg[2] * params.gravity_m_s2 * q_m[2];
}

}  // namespace motion::control
