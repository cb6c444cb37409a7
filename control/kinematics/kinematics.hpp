#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "control/models/spatial.hpp"
#include "control/types.hpp"

namespace motion::control {

/// Largest task space: 3 translations then 3 rotations.
inline constexpr int kMaxTaskDim = 6;

using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxTaskDim, 1>;
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxTaskDim, kMaxTaskDim>;
/// ẋ = J q̇: task_dim() rows (linear velocity first, then angular where the task has it), dof()
/// columns.
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxTaskDim, kMaxJoints>;

/// Why a kinematic computation gave no answer. Errors are values: nothing on the cycle's path
/// throws, and a failed call leaves its outputs unspecified but finite.
enum class KinematicsStatus : std::uint8_t {
  kOk = 0,
  kUnreachable = 1,    ///< no joint solution reaches the pose (outside the workspace)
  kSingular = 2,       ///< at or too near a singular pose for the requested map
  kOutsideLimits = 3,  ///< a solution exists only outside the joint limits
  kNoConvergence = 4,  ///< an iterative solver hit its iteration cap
  kNonFinite = 5,      ///< an input was NaN or Inf
};

/// Human-readable reason, for replies and logs (static storage; RT-safe).
const char* to_string(KinematicsStatus status) noexcept;

/// The tool's pose in the base frame. Robots whose platform cannot turn (delta-3) keep the
/// identity rotation and a 3-dimensional task.
struct TaskPose {
  Vec3 position_m = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
};

/// How near a pose is to losing rank, for refusing paths and damping laws.
struct SingularityMeasure {
  double inverse_condition = 0.0;  ///< σ_min/σ_max of the relevant Jacobian(s), 0 at a singularity
  bool singular = false;           ///< inverse_condition below the robot's stated threshold
};

/// Kinematics of one robot, serial or parallel: forward and inverse position maps, the velocity
/// map ẋ = J(q) q̇ and its derivative term J̇q̇. Task coordinates: position (m), then, where
/// task_dim() is 6, orientation. Angular rates in the world frame.
///
/// An instance owns its workspace: one instance per thread. After construction every method is
/// noexcept, allocation-free and RT-safe (iterative solvers have an iteration cap).
class Kinematics {
 public:
  virtual ~Kinematics() = default;
  virtual Eigen::Index dof() const noexcept = 0;
  virtual Eigen::Index task_dim() const noexcept = 0;

  /// Tool pose at joint position q.
  virtual KinematicsStatus forward(const JointVector& q, TaskPose& pose) noexcept = 0;
  /// Task Jacobian at q (task_dim() × dof()).
  virtual KinematicsStatus jacobian(const JointVector& q, TaskJacobian& j) noexcept = 0;
  /// The bias acceleration J̇(q, q̇) q̇ (task_dim() entries): ẍ = J q̈ + J̇q̇.
  virtual KinematicsStatus jacobian_dot_times_qdot(const JointVector& q, const JointVector& qd,
                                                   TaskVector& jdot_qd) noexcept = 0;
  /// Joint position that reaches `pose`. `seed` picks the branch or starts an iteration (the
  /// current position, typically); `q` is written only on kOk.
  virtual KinematicsStatus inverse(const TaskPose& pose, const JointVector& seed, JointVector& q) noexcept = 0;
  /// Distance from singularity at q.
  virtual SingularityMeasure singularity(const JointVector& q) noexcept = 0;
};

}  // namespace motion::control
