#include "control/kinematics/three_spheres.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace motion::control {

KinematicsStatus intersect_three_spheres(const Vec3& c0, const Vec3& c1, const Vec3& c2, double r, Vec3& p) noexcept {
  const Vec3 a = c1 - c0;
  const Vec3 b = c2 - c0;
  const Vec3 n = a.cross(b);
  const double n2 = n.squaredNorm();
  if (!std::isfinite(n2) || !std::isfinite(r)) return KinematicsStatus::kNonFinite;
  // Collinear centres: |a × b| small against |a||b| (the sine of the triangle's angle at c0).
  if (n2 <= 1e-24 * a.squaredNorm() * b.squaredNorm()) return KinematicsStatus::kSingular;
  const Vec3 to_centre = (a.squaredNorm() * b.cross(n) + b.squaredNorm() * n.cross(a)) / (2.0 * n2);
  const double h2 = r * r - to_centre.squaredNorm();
  if (h2 < 0.0) return KinematicsStatus::kUnreachable;
  const Vec3 unit = n / std::sqrt(n2);
  const double side = unit.z() > 0.0 ? -1.0 : 1.0;
  p = c0 + to_centre + side * std::sqrt(h2) * unit;
  return KinematicsStatus::kOk;
}

}  // namespace motion::control
