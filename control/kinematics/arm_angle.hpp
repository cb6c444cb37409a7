#pragma once

#include <cmath>

#include "control/kinematics/kinematics.hpp"

namespace motion::control {

/// One rotary arm of a delta-type robot. Its upper arm turns in the vertical plane spanned by
/// the horizontal unit vector a and z (up):
///   elbow(θ) = s + L_u (cos θ · a + sin θ · z),
/// θ the angle from the horizontal, positive up. The forearm (length L_f, ball joints at both
/// ends) must reach the platform joint c: |elbow(θ) − c| = L_f. With d = c − s this reads
///   A cos θ + B sin θ = C,  A = 2 L_u d·a,  B = 2 L_u d_z,  C = L_u² + |d|² − L_f²,
/// so θ = atan2(B, A) ± acos(C / √(A² + B²)). The '+' root is the elbow-out branch: its elbow
/// lies farther from the robot's axis than the other root's whenever the platform joint is
/// below the shoulder (d_z < 0, where a delta works), and it is continuous across that space.
struct ArmAngle {
  KinematicsStatus status = KinematicsStatus::kOk;
  double theta_rad = 0.0;
  double cos_theta = 1.0;  ///< cos θ and sin θ, for the velocity level without more trigonometry
  double sin_theta = 0.0;
  /// C / √(A² + B²) in [−1, 1]: ±1 where both roots meet (the arm's serial singularity).
  double reach_ratio = 0.0;
};

/// Solves one arm. `d` = platform joint − shoulder (m), `a` the arm's horizontal unit vector.
/// Out of reach (|C| > √(A² + B²)) is a status, never NaN. With cos β = A/ρ, sin β = B/ρ,
/// cos α = C/ρ and sin α = √(1 − cos² α), θ = β + α costs one square root and one atan2.
/// RT-safe.
inline ArmAngle solve_arm_angle(const Vec3& d, const Vec3& a, double upper_arm_m, double forearm_m) noexcept {
  ArmAngle out;
  const double big_a = 2.0 * upper_arm_m * d.dot(a);
  const double big_b = 2.0 * upper_arm_m * d.z();
  const double big_c = upper_arm_m * upper_arm_m + d.squaredNorm() - forearm_m * forearm_m;
  const double rho = std::hypot(big_a, big_b);
  if (!std::isfinite(rho) || !std::isfinite(big_c)) {
    out.status = KinematicsStatus::kNonFinite;
    return out;
  }
  // ρ = 0: the joint sits on the shoulder's axis line, where every θ or none reaches it.
  if (rho <= 1e-15 * (upper_arm_m * upper_arm_m + forearm_m * forearm_m)) {
    out.status = KinematicsStatus::kUnreachable;
    return out;
  }
  double k = big_c / rho;
  // A rounding-level overshoot at the boundary of reach is the boundary itself.
  constexpr double kBoundarySlack = 1e-13;
  if (k > 1.0 + kBoundarySlack || k < -1.0 - kBoundarySlack) {
    out.status = KinematicsStatus::kUnreachable;
    out.reach_ratio = k;
    return out;
  }
  k = std::fmin(1.0, std::fmax(-1.0, k));
  const double cb = big_a / rho, sb = big_b / rho, sa = std::sqrt(1.0 - k * k);
  out.cos_theta = cb * k - sb * sa;
  out.sin_theta = sb * k + cb * sa;
  out.theta_rad = std::atan2(out.sin_theta, out.cos_theta);
  out.reach_ratio = k;
  return out;
}

}  // namespace motion::control
