#include "control/trajectory/cartesian_curve.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace motion::control {

CartesianCurve CartesianCurve::line(const Vec3& from_m, const Vec3& to_m) {
  if (!from_m.allFinite() || !to_m.allFinite()) throw std::invalid_argument("line: end points must be finite");
  CartesianCurve c;
  c.kind_ = Kind::kLine;
  c.origin_ = from_m;
  c.length_ = (to_m - from_m).norm();
  c.e1_ = c.length_ > 0.0 ? Vec3((to_m - from_m) / c.length_) : Vec3::Zero();
  return c;
}

CartesianCurve CartesianCurve::circle(const Vec3& centre_m, double radius_m, const Vec3& normal,
                                      const Vec3& start_direction, double sweep_rad) {
  if (!centre_m.allFinite() || !normal.allFinite() || !start_direction.allFinite() || !std::isfinite(radius_m) ||
      !std::isfinite(sweep_rad)) {
    throw std::invalid_argument("circle: centre, radius, normal, start direction and sweep must be finite");
  }
  if (radius_m <= 0.0) throw std::invalid_argument("circle: radius must be positive");
  if (sweep_rad <= 0.0) throw std::invalid_argument("circle: sweep must be positive");
  if (normal.norm() < 1e-12) throw std::invalid_argument("circle: normal has zero length");
  const Vec3 n = normal.normalized();
  const Vec3 in_plane = start_direction - start_direction.dot(n) * n;
  if (in_plane.norm() < 1e-9 * std::fmax(1.0, start_direction.norm())) {
    throw std::invalid_argument("circle: start direction is parallel to the normal");
  }
  CartesianCurve c;
  c.kind_ = Kind::kCircle;
  c.origin_ = centre_m;
  c.e1_ = in_plane.normalized();
  c.e2_ = n.cross(c.e1_);
  c.radius_ = radius_m;
  c.length_ = radius_m * sweep_rad;
  return c;
}

CurvePoint CartesianCurve::at(double s_m) const noexcept {
  const double s = std::fmin(std::fmax(s_m, 0.0), length_);
  CurvePoint p;
  if (kind_ == Kind::kLine) {
    p.position_m = origin_ + s * e1_;
    p.tangent = e1_;
    p.curvature_per_m.setZero();
    return p;
  }
  const double phi = s / radius_;
  const double c = std::cos(phi), sn = std::sin(phi);
  p.position_m = origin_ + radius_ * (c * e1_ + sn * e2_);
  p.tangent = -sn * e1_ + c * e2_;
  p.curvature_per_m = -(c * e1_ + sn * e2_) / radius_;
  return p;
}

}  // namespace motion::control
