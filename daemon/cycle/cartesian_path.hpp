#pragma once

#include <optional>

#include "control/kinematics/kinematics.hpp"
#include "control/trajectory/cartesian_trajectory.hpp"
#include "daemon/cycle/group_params.hpp"

namespace motion::daemon {

/// The program circle's curve and time law. Set-up only; throws std::invalid_argument with the
/// reason for a circle that cannot be made (a normal along the start direction, a law that does
/// not plan).
void make_circle(const CircleParams& circle, control::CartesianCurve& curve, control::ArcTimeLaw& law);

/// A straight line from `from_m` to `to_m`, quintic on its arc in `duration_s`; false for
/// non-finite points or a duration that is not positive (then the outputs are unchanged). RT-safe.
bool make_line(const control::Vec3& from_m, const control::Vec3& to_m, double duration_s, control::CartesianCurve& curve,
               control::ArcTimeLaw& law) noexcept;

/// The one Cartesian source of a group whose robot has kinematics: the program's circle
/// (prepared, and walked for reach and singularity, at set-up) or an operator's line (walked by
/// the command check on the non-RT side before the command was queued, from the same joint
/// position), mapped through the robot's IK every cycle (control/trajectory/
/// cartesian_trajectory.hpp: q = IK(x), q̇ = J⁻¹ẋ, q̈ = J⁻¹(ẍ − J̇q̇)). After set-up every method
/// is RT-safe: the paths live in place, nothing is allocated.
class CartesianPath {
 public:
  /// `kinematics` must outlive the path; the path uses it on the RT thread only.
  explicit CartesianPath(control::Kinematics& kinematics);
  CartesianPath(const CartesianPath&) = delete;
  CartesianPath& operator=(const CartesianPath&) = delete;

  /// Set-up: the program's circle, walked from `seed` (the joints at its start). Throws
  /// std::runtime_error with the reason (where on the circle, and why) when it is refused.
  void prepare_circle(const CircleParams& circle, const control::JointVector& seed);
  bool has_circle() const noexcept { return circle_.has_value(); }
  /// The circle from its start. RT-safe.
  void start_circle() noexcept;
  /// A line of the tool point from where `from` puts it to `target_m` in `duration_s`, from
  /// rest at `from`. kOk when it runs; otherwise nothing changed. RT-safe.
  control::KinematicsStatus start_line(const control::JointVector& from, const control::Vec3& target_m,
                                       double duration_s) noexcept;

  /// The joint reference t seconds into the running path (clamped to its end). RT-safe.
  control::KinematicsStatus sample(double t_s, control::JointReference& out) noexcept;
  double duration_s() const noexcept;

 private:
  control::Kinematics& kin_;
  std::optional<control::CartesianTrajectory> circle_;
  std::optional<control::CartesianTrajectory> line_;
  control::CartesianTrajectory* active_ = nullptr;
  control::TaskPose pose_;
};

}  // namespace motion::daemon
