#pragma once

#include "control/kinematics/delta3_geometry.hpp"
#include "control/kinematics/kinematics.hpp"

namespace motion::control {

/// Everything the velocity level needs at one consistent (p, θ, θ̇), fixed-size.
/// With wᵢ = p + R_p uᵢ − elbowᵢ (forearm i, elbow to platform) and tᵢ = ∂elbowᵢ/∂θᵢ, the
/// time derivative of |wᵢ|² = L_f² gives J_x ṗ = J_θ θ̇ with J_x rows wᵢᵀ and
/// J_θ = diag(wᵢ·tᵢ), so ṗ = J θ̇, J = J_x⁻¹ J_θ. Differentiating once more,
/// J̇ = J_x⁻¹ (J̇_θ − J̇_x J) with ẇᵢ = ṗ − tᵢ θ̇ᵢ and ṫᵢ = −(elbowᵢ − shoulderᵢ) θ̇ᵢ.
struct Delta3Maps {
  Mat3 jx;                ///< rows wᵢᵀ (m)
  Vec3 jtheta;            ///< diagonal of J_θ, wᵢ·tᵢ (m²/rad)
  Mat3 j;                 ///< ṗ = J θ̇ (m/rad)
  Mat3 jdot;              ///< J̇(θ, θ̇)
  Vec3 jdot_qd;           ///< J̇ θ̇ (m/s²)
  double det_normalized;  ///< det J_x / L_f³: 0 at a parallel singularity, sign = assembly mode
};

/// The joint motion that makes the platform move with (p, ṗ, p̈), and the constraint
/// Jacobians it came from (for mapping platform forces to the joints: τ = J_θ J_x⁻ᵀ F).
struct Delta3Motion {
  Vec3 theta, theta_dot, theta_ddot;  ///< rad, rad/s, rad/s²
  Mat3 jx;                             ///< rows wᵢᵀ
  Vec3 jtheta;                         ///< wᵢ·tᵢ
};

/// Delta-3 kinematics in closed form (control/kinematics/delta3_geometry.hpp states the
/// convention): IK per arm on the elbow-out branch (control/kinematics/arm_angle.hpp), FK by
/// intersecting the three forearm spheres (lower solution), the analytic Jacobian from the
/// constraint equations. Task coordinates: the platform position (m), 3 of them.
///
/// Singularities: parallel (det J_x = 0, the forearms' directions coplanar: the platform
/// gains a free motion) and serial (wᵢ·tᵢ = 0, upper arm and forearm stretched or folded in
/// line: the workspace boundary, where the two IK branches meet). The measure is
/// min(σ_min/σ_max of J_x with unit rows, minᵢ |ŵᵢ·t̂ᵢ|), 1 at best, 0 at a singularity.
///
/// Every method after construction is noexcept, allocation-free and RT-safe; `seed` of
/// inverse() is not needed (the branch is fixed). A joint vector that is not of size 3 is
/// refused as kNonFinite. One instance per thread.
class Delta3Kinematics final : public Kinematics {
 public:
  /// Throws std::invalid_argument naming the problem (delta3_geometry_problem).
  explicit Delta3Kinematics(const Delta3Geometry& geometry);

  Eigen::Index dof() const noexcept override { return 3; }
  Eigen::Index task_dim() const noexcept override { return 3; }
  /// kUnreachable where the three spheres do not meet, kSingular where their centres are
  /// collinear. No joint-limit check (a pose out of limits still has a position).
  KinematicsStatus forward(const JointVector& q, TaskPose& pose) noexcept override;
  /// kSingular at a parallel singularity (J undefined; `j` is zeroed). A serial singularity
  /// gives a finite, rank-deficient J and kOk: singularity() tells.
  KinematicsStatus jacobian(const JointVector& q, TaskJacobian& j) noexcept override;
  KinematicsStatus jacobian_dot_times_qdot(const JointVector& q, const JointVector& qd,
                                           TaskVector& jdot_qd) noexcept override;
  /// The pose's rotation is ignored (the platform cannot turn). kUnreachable out of reach,
  /// kOutsideLimits when an arm's angle is outside [joint_min_rad, joint_max_rad].
  KinematicsStatus inverse(const TaskPose& pose, const JointVector& seed, JointVector& q) noexcept override;
  SingularityMeasure singularity(const JointVector& q) noexcept override;

  // Fixed-size forms, for the delta's dynamics and for benchmarks. RT-safe.
  KinematicsStatus forward_position(const Vec3& theta, Vec3& p) const noexcept;
  KinematicsStatus inverse_position(const Vec3& p, Vec3& theta) const noexcept;
  /// J, J̇ and J̇θ̇ at a consistent pair (p = FK(θ)); kSingular at a parallel singularity.
  KinematicsStatus maps(const Vec3& p, const Vec3& theta, const Vec3& theta_dot, Delta3Maps& out) const noexcept;
  /// Inverse kinematics at the position, velocity and acceleration level in one pass. The
  /// velocity map is diagonal in this direction: J_x ṗ = J_θ θ̇ gives θ̇ᵢ = wᵢ·ṗ / (wᵢ·tᵢ), and
  /// its derivative θ̈ᵢ = (wᵢ·p̈ + |ẇᵢ|² − wᵢ·ṫᵢ θ̇ᵢ) / (wᵢ·tᵢ): no matrix to invert.
  /// kSingular where an arm is at its serial singularity (wᵢ·tᵢ = 0) or J_x is singular; on
  /// any status but kOk `out` is partly written and meaningless.
  KinematicsStatus inverse_motion(const Vec3& p, const Vec3& p_dot, const Vec3& p_ddot, Delta3Motion& out) const noexcept;
  /// The measure above at a consistent pair (p = FK(θ)).
  double singularity_measure(const Vec3& p, const Vec3& theta) const noexcept;

  const Delta3Geometry& geometry() const noexcept { return g_; }
  /// uᵢ, the radial unit of arm i.
  const Vec3& radial(int arm) const noexcept { return u_[arm]; }
  /// Elbow of arm i at angle θ (m).
  Vec3 elbow(int arm, double theta_rad) const noexcept;

 private:
  Delta3Geometry g_;
  Vec3 u_[3];
};

}  // namespace motion::control
