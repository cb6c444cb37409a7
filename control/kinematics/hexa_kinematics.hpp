#pragma once

#include "control/kinematics/hexa_geometry.hpp"
#include "control/kinematics/kinematics.hpp"

namespace motion::control {

using HexaMatrix = Eigen::Matrix<double, 6, 6>;
using HexaVector = Eigen::Matrix<double, 6, 1>;

/// Kinematics of the 6-DOF hexa delta (control/kinematics/hexa_geometry.hpp states the
/// convention). Task coordinates: platform position (m), then orientation; velocities are
/// (v; ω), ω in the world frame.
///
/// With wᵢ = p + R cᵢ − elbowᵢ, rᵢ = R cᵢ and tᵢ = ∂elbowᵢ/∂θᵢ, the derivative of
/// |wᵢ|² = L_f² gives J_x (v; ω) = J_θ θ̇, J_x rows (wᵢᵀ, (rᵢ × wᵢ)ᵀ), J_θ = diag(wᵢ·tᵢ).
///   IK: per arm in closed form, elbow-out (control/kinematics/arm_angle.hpp).
///   FK: Newton–Raphson on the six constraints |wᵢ|² − L_f² = 0, updating p additively and R
///       by the rotation of the angular step, from a warm start (the last solution, or the
///       home pose), at most fk_max_iterations steps: kNoConvergence past the cap, or when it
///       lands on the mirrored assembly with the platform above the base (z ≥ 0).
///   Singularity measure: min(σ_min/σ_max of J_x with unit wᵢ and its angular columns divided
///       by R_p, minᵢ |ŵᵢ·t̂ᵢ|).
/// Every method after construction is noexcept, allocation-free and RT-safe. One instance per
/// thread: forward() keeps its warm start.
class HexaKinematics final : public Kinematics {
 public:
  /// Throws std::invalid_argument naming the problem (hexa_geometry_problem).
  explicit HexaKinematics(const HexaGeometry& geometry);

  Eigen::Index dof() const noexcept override { return 6; }
  Eigen::Index task_dim() const noexcept override { return 6; }
  KinematicsStatus forward(const JointVector& q, TaskPose& pose) noexcept override;
  /// Needs the pose, so runs forward() first (warm-started). kSingular at a parallel
  /// singularity (J undefined, `j` zeroed).
  KinematicsStatus jacobian(const JointVector& q, TaskJacobian& j) noexcept override;
  KinematicsStatus jacobian_dot_times_qdot(const JointVector& q, const JointVector& qd,
                                           TaskVector& jdot_qd) noexcept override;
  /// `seed` is not needed (closed form).
  KinematicsStatus inverse(const TaskPose& pose, const JointVector& seed, JointVector& q) noexcept override;
  SingularityMeasure singularity(const JointVector& q) noexcept override;

  /// J (6×6) and J̇θ̇ at a consistent pose and joint position (pose = FK(θ)). RT-safe.
  KinematicsStatus maps(const TaskPose& pose, const HexaVector& theta, const HexaVector& theta_dot, HexaMatrix& j,
                        HexaVector& jdot_qd) const noexcept;
  /// Iterations the last forward() took.
  int last_iterations() const noexcept { return last_iterations_; }
  /// Where the next forward() starts.
  void set_warm_start(const TaskPose& pose) noexcept { warm_ = pose; }
  /// Platform level and centred with every θ = 0.
  const TaskPose& home() const noexcept { return home_; }
  const HexaGeometry& geometry() const noexcept { return g_; }
  /// Arm i's shoulder, the horizontal unit of its plane, and its platform joint in the
  /// platform frame (i = 0..5).
  const Vec3& shoulder(int arm) const noexcept { return s_[arm]; }
  const Vec3& arm_direction(int arm) const noexcept { return a_[arm]; }
  const Vec3& platform_joint(int arm) const noexcept { return c_[arm]; }

 private:
  /// Forearm vectors, platform lever arms and tangents at (p, R, θ).
  void arm_vectors(const TaskPose& pose, const HexaVector& theta, Vec3* w, Vec3* r, Vec3* t) const noexcept;

  HexaGeometry g_;
  Vec3 a_[6];      // radial unit of each arm's plane
  Vec3 s_[6];      // shoulders
  Vec3 c_[6];      // platform joints in the platform frame
  TaskPose home_;
  TaskPose warm_;
  int last_iterations_ = 0;
};

}  // namespace motion::control
