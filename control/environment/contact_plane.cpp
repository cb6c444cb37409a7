#include "control/environment/contact_plane.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace motion::control {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("contact plane: ") + what);
}

}  // namespace

ContactPlane::ContactPlane(const ContactPlaneParams& params) : params_(params) {
  require(params.point_m.allFinite(), "point_m must be finite");
  require(params.normal.allFinite() && params.normal.norm() > 1e-12, "normal must be a finite, non-zero vector");
  require(std::isfinite(params.stiffness_n_m) && params.stiffness_n_m > 0.0, "stiffness_n_m must be > 0");
  require(std::isfinite(params.damping_n_s_m) && params.damping_n_s_m >= 0.0, "damping_n_s_m must be >= 0");
  require(std::isfinite(params.friction_coefficient) && params.friction_coefficient >= 0.0,
          "friction_coefficient must be >= 0");
  require(std::isfinite(params.friction_velocity_m_s) && params.friction_velocity_m_s > 0.0,
          "friction_velocity_m_s must be > 0");
  params_.normal.normalize();
}

double ContactPlane::distance(const Vec3& position_m) const noexcept {
  return params_.normal.dot(position_m - params_.point_m);
}

ContactForce ContactPlane::force(const Vec3& position_m, const Vec3& velocity_m_s) const noexcept {
  ContactForce out;
  const double depth = -distance(position_m);
  if (!(depth > 0.0)) return out;  // also false for NaN: no force from a non-finite state
  const Vec3& n = params_.normal;
  const double normal_speed = n.dot(velocity_m_s);  // > 0 when leaving the surface
  const double fn = std::max(0.0, params_.stiffness_n_m * depth - params_.damping_n_s_m * normal_speed);
  const Vec3 sliding = velocity_m_s - normal_speed * n;
  const double speed = sliding.norm();
  const double scale = params_.friction_coefficient * fn / std::max(speed, params_.friction_velocity_m_s);
  out.force_n = fn * n - scale * sliding;
  out.penetration_m = depth;
  out.in_contact = true;
  return out;
}

}  // namespace motion::control
