#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "control/kinematics/kinematics.hpp"
#include "control/models/chain_data.hpp"

namespace motion::control {

/// What a serial chain's tool is and how its inverse kinematics searches.
struct SerialKinematicsConfig {
  /// The tool centre point's frame in the last link's frame.
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  /// 6: position and orientation of the tool; 3: its position only (the orientation is free).
  Eigen::Index task_dim = 6;
  /// Joint limits (rad or m), one per joint with lower ≤ upper; ±infinity where a joint has
  /// none. Empty vectors mean no limits at all.
  JointVector lower_limit;
  JointVector upper_limit;
  /// Inverse kinematics by damped least squares: iteration cap and convergence tolerances.
  int max_iterations = 100;
  double position_tolerance_m = 1e-11;
  double orientation_tolerance_rad = 1e-11;
  /// Largest joint step per iteration (rad or m): keeps the first steps from a far seed sane.
  double max_step = 0.5;
  /// Floor of the damping λ² added to J Jᵀ (m²); the damping grows with the squared error.
  double min_damping = 1e-9;
  /// Length that makes the angular rows of J commensurate with the linear ones when measuring
  /// singularity (σ of [J_v; L·J_ω]), about the arm's reach (m).
  double characteristic_length_m = 0.5;
  /// inverse_condition below this counts as singular.
  double singular_threshold = 1e-2;
};

/// Kinematics of a serial chain (control/models' ChainModel) with a tool frame: forward
/// kinematics and the geometric Jacobian from the chain's own algorithms, J̇q̇ by a forward
/// recursion, inverse kinematics by damped least squares (Levenberg–Marquardt damping
/// λ² = λ₀² + ½|e|²) projected onto the joint limits, with an iteration cap.
///
/// Errors are values: an inverse whose target lies beyond the chain's reach is kUnreachable
/// (checked against a reach bound first, then by the search stalling at a non-zero residual);
/// one whose only solution found lies outside the limits is kOutsideLimits; a search that is
/// still improving at the cap is kNoConvergence; NaN/Inf input is kNonFinite.
class SerialKinematics final : public Kinematics {
 public:
  /// Copies the model. Throws std::invalid_argument naming the field for a task_dim other than
  /// 3 or 6, limits of the wrong length, lower > upper, NaN, or a non-positive tolerance,
  /// step, iteration cap or length. A chain with fewer joints than task rows is accepted; it
  /// is singular everywhere.
  SerialKinematics(const ChainModel& model, const SerialKinematicsConfig& config);

  Eigen::Index dof() const noexcept override { return model_.dof(); }
  Eigen::Index task_dim() const noexcept override { return config_.task_dim; }

  KinematicsStatus forward(const JointVector& q, TaskPose& pose) noexcept override;
  KinematicsStatus jacobian(const JointVector& q, TaskJacobian& j) noexcept override;
  KinematicsStatus jacobian_dot_times_qdot(const JointVector& q, const JointVector& qd,
                                           TaskVector& jdot_qd) noexcept override;
  KinematicsStatus inverse(const TaskPose& pose, const JointVector& seed, JointVector& q) noexcept override;
  SingularityMeasure singularity(const JointVector& q) noexcept override;

  const ChainModel& model() const noexcept { return model_; }
  const SerialKinematicsConfig& config() const noexcept { return config_; }
  /// Upper bound of the distance from joint 1's origin to the tool point (m); +inf when a
  /// prismatic joint has no limit. Targets farther away are unreachable without a search.
  double reach_bound_m() const noexcept { return reach_m_; }

 private:
  enum class Search : unsigned char { kConverged, kStalled, kCapped };
  /// One damped least-squares search from q_ (updated in place); `clamp` projects every step
  /// onto the limits. RT-safe.
  Search search(const TaskPose& target, bool clamp) noexcept;
  /// Task error of the tool pose at q_ from `target` (position, then orientation). RT-safe.
  void task_error(const TaskPose& target) noexcept;
  bool within_limits(const JointVector& q) const noexcept;
  /// Moves revolute joints by whole turns into their limits where that is possible. RT-safe.
  void wrap_into_limits(JointVector& q) const noexcept;

  ChainModel model_;
  ChainData data_;
  SerialKinematicsConfig config_;
  double reach_m_ = 0.0;
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints> j6_;
  TaskJacobian j_;
  TaskVector e_, y_;
  TaskMatrix a_;
  JointVector q_, dq_;
  Eigen::LDLT<TaskMatrix> ldlt_;
  Eigen::SelfAdjointEigenSolver<TaskMatrix> eigen_;
};

}  // namespace motion::control
