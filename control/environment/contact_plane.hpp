#pragma once

#include "control/models/spatial.hpp"

namespace motion::control {

/// A flat surface (a wall, a table) that pushes back on a point that enters it: a spring and a
/// damper along the normal (Kelvin–Voigt, never pulling), Coulomb friction across it.
struct ContactPlaneParams {
  Vec3 point_m = Vec3::Zero();    ///< any point on the surface, base frame
  Vec3 normal = Vec3::UnitZ();    ///< out of the material, towards free space (normalised on build)
  double stiffness_n_m = 0.0;     ///< > 0
  double damping_n_s_m = 0.0;     ///< ≥ 0
  double friction_coefficient = 0.0;  ///< Coulomb μ ≥ 0
  /// Below this sliding speed the friction force grows linearly with speed (a regularised
  /// Coulomb law, so an integrator at a fixed step does not chatter at standstill). > 0.
  double friction_velocity_m_s = 1e-3;
};

/// The force the surface puts on the point, and how deep the point is.
struct ContactForce {
  Vec3 force_n = Vec3::Zero();  ///< on the point, base frame
  double penetration_m = 0.0;   ///< ≥ 0; 0 when not in contact
  bool in_contact = false;
};

class ContactPlane {
 public:
  /// Throws std::invalid_argument naming the parameter when one is non-finite or out of range
  /// (zero normal, stiffness ≤ 0, damping or friction < 0, friction velocity ≤ 0).
  explicit ContactPlane(const ContactPlaneParams& params);

  const ContactPlaneParams& params() const noexcept { return params_; }

  /// Signed distance of p from the surface along the normal: negative inside. RT-safe.
  double distance(const Vec3& position_m) const noexcept;

  /// Contact force on a point at `position_m` moving at `velocity_m_s`. The normal part is
  /// k·d + b·ḋ (d the penetration, ḋ its rate), clamped at zero so the surface never pulls;
  /// the tangential part opposes sliding with magnitude ≤ μ·|F_n|. RT-safe, allocation-free.
  ContactForce force(const Vec3& position_m, const Vec3& velocity_m_s) const noexcept;

 private:
  ContactPlaneParams params_;
};

}  // namespace motion::control
