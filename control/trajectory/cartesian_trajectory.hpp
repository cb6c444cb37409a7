#pragma once

#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "control/kinematics/kinematics.hpp"
#include "control/trajectory/arc_time_law.hpp"
#include "control/trajectory/cartesian_curve.hpp"

namespace motion::control {

/// What walking a path before the move found: kOk, or the first failure and where.
struct PathCheck {
  KinematicsStatus status = KinematicsStatus::kOk;
  double arc_m = 0.0;                 ///< arc length of the failing sample (or the path's length)
  Vec3 position_m = Vec3::Zero();     ///< the tool position there
  bool branch_jump = false;           ///< the joint solution jumped between samples (kSingular)
  double min_inverse_condition = 1.0;  ///< smallest singularity measure met on the checked part
  int samples = 0;
};

/// "out of reach at s = 0.120 m (x, y, z) = (…)", for replies and logs. Set-up code.
std::string describe(const PathCheck& check);

/// A Cartesian path (line or circle, control/trajectory/cartesian_curve.hpp) under a time law
/// on its arc (control/trajectory/arc_time_law.hpp), mapped through any robot's Kinematics into
/// a joint reference every cycle:
///   q = IK(x(t)),  q̇ = J⁻¹ ẋ,  q̈ = J⁻¹ (ẍ − J̇ q̇),
/// with J⁻¹ the inverse for a square J and the minimum-norm right inverse Jᵀ(JJᵀ)⁻¹ for a
/// redundant robot. The tool keeps the orientation given at construction (task_dim() = 6); a
/// planar robot (task_dim() = 2) follows the path's x and y.
///
/// Nothing moves before check() has walked the whole path: the IK at every `max_step_m` of
/// arc and at both ends, the singularity measure at each, and the joint step between samples
/// (a jump several times larger than J⁻¹Δx means the IK changed branch: a singularity was
/// crossed between samples). A path that leaves the workspace, meets the joint limits or comes
/// nearer a singularity than the robot's threshold is refused with the place and the reason,
/// and sample() refuses to run it.
class CartesianTrajectory {
 public:
  /// Throws std::invalid_argument when the robot has fewer joints than task coordinates, the
  /// time law's length is not the curve's, or `rotation` is not a rotation.
  CartesianTrajectory(Kinematics& kinematics, const CartesianCurve& curve, const ArcTimeLaw& law,
                      const Mat3& rotation = Mat3::Identity());

  /// Walks the path from the joint position `seed` (the robot's current one). Not RT-safe in
  /// time (thousands of IK calls), but allocation-free; call it before the move is accepted.
  PathCheck check(const JointVector& seed, double max_step_m = 5e-4) noexcept;
  bool accepted() const noexcept { return accepted_; }
  /// Accepts the path without walking it: for a path that check() has accepted on another
  /// instance from this same `seed` (motiond's command check walks an operator's line before
  /// the command is queued; the cycle then takes the same line from the same joint position).
  /// Solves the start's IK only, as check() does last. RT-safe.
  KinematicsStatus accept_walked(const JointVector& seed) noexcept;

  /// The joint reference at t (s from the start). On a failure (or before an accepted check)
  /// it holds the last good position at rest and returns why. RT-safe.
  KinematicsStatus sample(double t_s, JointReference& out) noexcept;
  /// The tool's desired position, velocity and acceleration at t. RT-safe.
  void desired(double t_s, Vec3& p_m, Vec3& v_m_s, Vec3& a_m_s2) const noexcept;
  double duration_s() const noexcept { return law_.duration(); }

 private:
  /// Solves J y = rhs for the minimum-norm y; false if J (or JJᵀ) is singular.
  bool solve_velocity(const TaskVector& rhs, JointVector& y) noexcept;

  Kinematics& kin_;
  CartesianCurve curve_;
  ArcTimeLaw law_;
  TaskPose pose_;
  Eigen::Index n_, m_;
  Eigen::Index p_;  // task coordinates that are positions (a planar robot has 2)
  bool accepted_ = false;
  JointVector last_q_, q_, step_;
  TaskJacobian j_;
  TaskMatrix square_;
  TaskVector xd_, xdd_, bias_, dx_;
  Eigen::PartialPivLU<TaskMatrix> lu_;
  Eigen::LDLT<TaskMatrix> ldlt_;
};

}  // namespace motion::control
