#include "control/environment/environment.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace motion::control {

void Environment::add(const ContactPlaneParams& params) {
  if (planes_.size() >= kMaxContactPlanes) {
    throw std::invalid_argument("environment: at most " + std::to_string(kMaxContactPlanes) + " planes");
  }
  planes_.emplace_back(params);  // within the reserved capacity
}

EnvironmentContact Environment::contact(const Vec3& position_m, const Vec3& velocity_m_s) const noexcept {
  EnvironmentContact out;
  for (const ContactPlane& plane : planes_) {
    const ContactForce f = plane.force(position_m, velocity_m_s);
    if (!f.in_contact) continue;
    out.force_n += f.force_n;
    out.penetration_m = std::max(out.penetration_m, f.penetration_m);
    ++out.planes_in_contact;
  }
  return out;
}

double Environment::stored_energy(const Vec3& position_m) const noexcept {
  double energy = 0.0;
  for (const ContactPlane& plane : planes_) {
    const double depth = -plane.distance(position_m);
    if (depth > 0.0) energy += 0.5 * plane.params().stiffness_n_m * depth * depth;
  }
  return energy;
}

}  // namespace motion::control
