#pragma once

#include <array>

#include <Eigen/Core>

#include "control/compliant/learned_feedforward.hpp"
#include "control/compliant/pose_force_law.hpp"
#include "control/laws/controller.hpp"
#include "control/laws/impedance_params.hpp"

namespace motion::control {

/// What the group law needs besides the learned feedforward.
struct CompliantForceLawConfig {
  LearnedFeedforward feedforward;     ///< its tool inertia and sensor compliance tune the force law
  bool end_effector_feedforward = true;  ///< false: x_d = x_t (the robot level only)
  Vec3 tcp_offset_m = Vec3::Zero();   ///< x_a = q + offset: the flange to the virtual TCP
  double object_stiffness_n_m = 0.0;  ///< believed, > 0: C_env = 1 / it along every axis
  double impact_fraction = 0.2;       ///< approach speed: the impact peaks at this × |f_d|
  double period_s = 0.004;
};

/// The compliant-sensor cell's law in a group's cycle, a position law: its output is the axes'
/// position command q_c (CSP), the torque it returns is zero.
///
/// Position along the free axes through the learned feedforward, whose filters use future
/// samples of the reference: the law takes each cycle's reference as the newest sample of the
/// TCP path x_t and acts on the sample `delay_cycles()` old,
///   x_d(j) = K_e[x_t](j)        the end-effector filter (eq. 10, n₁ past, n₂ future samples)
///   q_c(k) = K_r[x_d − o](k)    the robot filter (eq. 5, n future samples), o the TCP offset,
/// each computed once per cycle into a preallocated window (delay n₂ + n cycles).
/// Force along an axis with a force target (PoseForceLaw, the contact-scaled form x_t = x_a +
/// C_t (f̂ − f_d)), its x_d sent directly (the force law's output is not known ahead); the
/// approach speed is the rule of control/compliant/force_experiment.hpp at the believed object
/// stiffness and the tool mass the file identifies. A cleared target hands the axis back to
/// the path at that same speed. Allocation-free after construction.
class CompliantForceLaw final : public Controller {
 public:
  /// Throws std::invalid_argument for a file with filters of another dimension than 3, or
  /// invalid force-law parameters.
  explicit CompliantForceLaw(const CompliantForceLawConfig& config);

  Eigen::Index dof() const noexcept override { return 3; }
  /// Every window filled with the measured pose (at rest), no force target kept. RT-safe.
  void reset(const JointState& state) noexcept override;
  /// q_c into command(); `tau_nm` zero. RT-safe.
  LawStatus update(const JointReference& reference, const JointState& state, double dt_s,
                   JointVector& tau_nm) noexcept override;

  /// The sensor's displacement s_a this cycle (translation, rotation vector). RT-safe.
  void set_displacement(const Vec6& displacement) noexcept { displacement_ = displacement; }
  /// f_d along translation `axis` (the object's force on the tool, N, ≠ 0). RT-safe.
  ImpedanceCheck set_force_target(Eigen::Index axis, double force_n) noexcept;
  /// Back to position along `axis`. RT-safe.
  ImpedanceCheck clear_force_target(Eigen::Index axis) noexcept;
  bool force_active(Eigen::Index axis) const noexcept { return axis >= 0 && axis < 3 && force_[static_cast<std::size_t>(axis)]; }
  double force_target(Eigen::Index axis) const noexcept { return desired_force_[axis]; }

  /// The axes' position command of the last update (velocity: its difference). RT-safe.
  const JointReference& command() const noexcept { return command_; }
  /// x_t(k): the TCP target the command of this cycle is for (the reference delay_cycles() ago).
  const Vec3& target() const noexcept { return target_; }
  /// What the axes track, against which the group judges its following error: x_t − o, and on
  /// an axis under force (or handed back) the command itself. RT-safe.
  const JointReference& tracked() const noexcept { return tracked_; }
  /// f̂ of the last update: the contact part of s_a over the sensor compliance.
  const Vec3& sensed_force() const noexcept { return out_.sensed_force_n; }
  /// Cycles between a reference sample and the command made for it.
  int delay_cycles() const noexcept { return delay_; }
  /// The reference has been still for long enough that every window holds it: the path's
  /// command no longer moves (a stop waits for this before the drives are disabled). RT-safe.
  bool at_rest() const noexcept { return still_cycles_ >= targets_.cols() + desired_.cols(); }
  const CompliantForceLawConfig& config() const noexcept { return config_; }

 private:
  static void shift_in(Eigen::MatrixXd& window, const Vec3& newest) noexcept;

  CompliantForceLawConfig config_;
  PreviewFilter end_effector_, robot_;
  PoseForceLaw force_law_;
  WindowedAcceleration acceleration_;
  int delay_ = 0;
  Eigen::Index still_cycles_ = 0;  ///< consecutive cycles whose reference equalled the last one
  Eigen::MatrixXd targets_;  ///< x_t(k − n₁ … k + delay): the newest column is this cycle's reference
  Eigen::MatrixXd desired_;  ///< x_d(k − robot.past … k + robot.future) − o
  JointVector filtered_;     ///< one filter output
  Vec3 target_ = Vec3::Zero();
  Vec6 displacement_ = Vec6::Zero();
  Vec3 desired_force_ = Vec3::Zero();
  std::array<bool, 3> force_{};
  std::array<bool, 3> releasing_{};  ///< a cleared force axis on its way back to the path
  PoseForceLawOutput out_;
  JointReference command_;
  JointReference tracked_;
  Vec3 previous_command_ = Vec3::Zero();
};

}  // namespace motion::control
