#pragma once

#include <array>

#include "control/kinematics/kinematics.hpp"
#include "control/laws/controller.hpp"
#include "control/laws/force_loop.hpp"
#include "control/laws/gain_ramp.hpp"
#include "control/laws/impedance_params.hpp"
#include "control/laws/sampled_gain_limit.hpp"
#include "control/laws/task_inertia.hpp"
#include "control/models/dynamics_model.hpp"

namespace motion::control {

/// Where the tool should be at one instant: pose, twist and acceleration (base frame; angular
/// rates about the base axes). Vectors have the kinematics' task_dim() entries.
struct TaskReference {
  TaskPose pose;
  TaskVector velocity;      ///< ẋ_ref (m/s, rad/s)
  TaskVector acceleration;  ///< ẍ_ref (m/s², rad/s²)
  void resize(Eigen::Index task_dim) {
    velocity.setZero(task_dim);
    acceleration.setZero(task_dim);
  }
};

/// What the last update saw and commanded, for telemetry (task_dim entries each).
struct ImpedanceTelemetry {
  TaskPose pose;               ///< x: the tool's pose
  TaskVector twist;            ///< ẋ = J q̇
  TaskVector error;            ///< x̃ = x − (x_ref + Δ): position (m), orientation (rotation vector, rad)
  TaskVector wrench_n;         ///< the F_ext the law used (zero without a sensor)
  TaskVector force_target_n;   ///< f_d on force axes, 0 elsewhere
  TaskVector force_offset;     ///< Δ of the force loop (m)
  TaskVector stiffness;        ///< diagonal of K_d in effect (ramping after a change, limited without a sensor)
  TaskVector damping;          ///< diagonal of B_d in effect
  bool gains_limited = false;  ///< without a sensor: a mode was softened to the sampled loop's rule
  double inverse_condition = 0.0;  ///< of the task inertia: 0 singular, 1 isotropic
  bool singularity_damped = false;
};

/// Result of a force-target command; `joint` and `needed_nm` say which limit refused it.
struct ForceTargetResult {
  ImpedanceCheck status = ImpedanceCheck::kOk;
  Eigen::Index joint = -1;
  double needed_nm = 0.0;
  double limit_nm = 0.0;
};

/// Cartesian impedance control (task-space inverse dynamics) for any robot with a Kinematics
/// and a DynamicsModel: the tool behaves as M_d x̃̈ + B_d x̃̇ + K_d x̃ = F_ext, x̃ = x − x_ref,
/// with diagonal M_d, B_d, K_d per task axis. With F_imp = −K_d x̃ − B_d x̃̇:
///
///  * kMeasured (force/torque sensor):
///      a   = ẍ_ref + M_d⁻¹(F_imp + F_ext) − J̇q̇,
///      τ   = M̂ (J̄ a + N q̈₀) + Ĉq̇ + ĝ − Jᵀ F_ext          (the RNEA of the law's model)
///    so with an exact model ẍ = ẍ_ref + M_d⁻¹(F_imp + F_ext) exactly: apparent inertia M_d.
///  * kUnmeasured (no sensor; Ott's passive form):
///      q̇_r = J̄ ẋ_ref,   q̈_r = J̄ (ẍ_ref − J̇(q̇_r) q̇_r) + N q̈₀,
///      τ   = M̂ q̈_r + Ĉ(q, q̇) q̇_r + ĝ + Jᵀ F_imp
///    so Λ x̃̈ + μ x̃̇ + B_d x̃̇ + K_d x̃ = F_ext: apparent inertia Λ(q), passive for fixed x_ref;
///    modes of Λ⁻¹K_d, Λ⁻¹B_d beyond the sampled loop's rule softened (SampledGainLimit).
///
/// Orientation error as a rotation vector (control/kinematics/orientation_error.hpp). The
/// posture q̈₀ acts in the nullspace only (J N = 0). Λ, J̄, N come from TaskInertia, which
/// fades Λ to zero in directions heavier than max_apparent_mass_kg (singularity damping).
/// Force targets run the ForceLoop on the references of chosen translation axes. K_d/B_d
/// changes ramp over gain_ramp_s. τ is clipped to the torque limits (status kSaturated; the
/// force loop holds while clipped). The law's states are the force offsets and the ramps.
///
/// One caller thread (the group's cycle). update() and the setters are noexcept, RT-safe and
/// allocation-free.
class CartesianImpedance final : public Controller {
 public:
  /// `kinematics` and `model` are the law's own (not the plant's) and must outlive it; their
  /// dof must agree. Throws std::invalid_argument from validate_impedance_config() or for a
  /// dof mismatch.
  CartesianImpedance(Kinematics& kinematics, DynamicsModel& model, const ImpedanceConfig& config);

  Eigen::Index dof() const noexcept override { return n_; }
  Eigen::Index task_dim() const noexcept { return m_; }

  /// Clears the force loop, ends gain ramps at their targets, takes the posture from `state`.
  void reset(const JointState& state) noexcept override;

  /// The task-space cycle: reference, the measured wrench at the tool (base frame, the
  /// environment's force and torque on the tool; ignored when kUnmeasured), and the state.
  /// Inputs of the wrong size or not finite give zero torque and kNonFinite.
  LawStatus update(const TaskReference& reference, const TaskVector& wrench_n, const JointState& state, double dt_s,
                   JointVector& tau_nm) noexcept;

  /// The joint-space form of Controller: the task reference is the forward kinematics of the
  /// joint reference (ẋ_ref = J q̇_ref, ẍ_ref = J q̈_ref + J̇q̇_ref), the posture is the joint
  /// reference's position, and the wrench is the last set_measured_wrench().
  LawStatus update(const JointReference& reference, const JointState& state, double dt_s,
                   JointVector& tau_nm) noexcept override;

  /// The F/T reading for the joint-space form of update(). RT-safe.
  void set_measured_wrench(const TaskVector& wrench_n) noexcept { wrench_ = wrench_n; }
  /// Joint posture (dof() entries) for the nullspace term (task-space form). RT-safe.
  void set_posture(const JointVector& q) noexcept { posture_ = q; }

  /// New K_d and B_d for one axis, reached over gain_ramp_s. Refused (nothing changes) when
  /// they are not finite and positive or break the discrete-time rule. RT-safe.
  ImpedanceCheck set_axis_gains(Eigen::Index axis, double stiffness, double damping) noexcept;

  /// Regulates the contact force along translation axis `axis` to `force_n` (the environment's
  /// force on the tool along that base axis). Refused without a sensor, on a rotation axis, or
  /// when holding the resulting wrench at pose `q` would need more than a joint's torque limit
  /// (statics τ = g(q) − Jᵀ F). RT-safe.
  ForceTargetResult set_force_target(Eigen::Index axis, double force_n, const JointVector& q) noexcept;
  /// Back to position along `axis` (the reference returns smoothly). RT-safe.
  void clear_force_target(Eigen::Index axis) noexcept;

  const ImpedanceTelemetry& telemetry() const noexcept { return telemetry_; }
  /// The force loop: which axes regulate a force, to what target, with what offset.
  const ForceLoop& force_loop() const noexcept { return force_; }
  const ImpedanceConfig& config() const noexcept { return config_; }

 private:
  LawStatus fail(JointVector& tau) noexcept;

  Kinematics& kin_;
  DynamicsModel& model_;
  ImpedanceConfig config_;
  Eigen::Index n_, m_;
  TaskInertia inertia_;
  SampledGainLimit gain_limit_;
  ForceLoop force_;
  std::array<GainRamp, kMaxTaskDim> stiffness_{}, damping_{};
  ImpedanceTelemetry telemetry_;
  bool saturated_ = false;

  // Workspace.
  TaskReference joint_form_ref_;
  TaskJacobian j_;
  TaskVector wrench_, error_rate_, jdot_qd_, impedance_force_, accel_, static_wrench_;
  JointVector posture_, qdd_, qdd0_, qr_, tau_, torque_check_;
  JointMatrix mass_, coriolis_;
};

}  // namespace motion::control
