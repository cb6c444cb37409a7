#pragma once

#include "control/models/spatial.hpp"

namespace motion::control {

/// A point of a curve parametrised by arc length s: position, dp/ds (unit) and d²p/ds².
struct CurvePoint {
  Vec3 position_m = Vec3::Zero();
  Vec3 tangent = Vec3::Zero();
  Vec3 curvature_per_m = Vec3::Zero();
};

/// A Cartesian path for the tool: a straight line or an arc of a circle, by arc length.
/// Built by set-up code (the factories throw std::invalid_argument); at() is RT-safe.
class CartesianCurve {
 public:
  /// From `from` to `to`; a zero-length line holds its point.
  static CartesianCurve line(const Vec3& from_m, const Vec3& to_m);
  /// Centre, radius > 0, the plane's normal, the direction from the centre to the start point
  /// (projected into the plane; must not be parallel to the normal), and the swept angle
  /// (rad, > 0, right-handed about the normal; 2π is a full circle):
  ///   p(φ) = c + r (cos φ e₁ + sin φ e₂),  e₁ = start direction, e₂ = n × e₁,  φ = s / r.
  static CartesianCurve circle(const Vec3& centre_m, double radius_m, const Vec3& normal, const Vec3& start_direction,
                               double sweep_rad);

  double length_m() const noexcept { return length_; }
  /// Clamps s to [0, length]. RT-safe.
  CurvePoint at(double s_m) const noexcept;

 private:
  enum class Kind { kLine, kCircle };
  CartesianCurve() = default;

  Kind kind_ = Kind::kLine;
  Vec3 origin_ = Vec3::Zero();  // line start or circle centre
  Vec3 e1_ = Vec3::Zero();      // line direction or circle start direction
  Vec3 e2_ = Vec3::Zero();
  double radius_ = 0.0;
  double length_ = 0.0;
};

}  // namespace motion::control
