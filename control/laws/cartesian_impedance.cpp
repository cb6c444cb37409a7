#include "control/laws/cartesian_impedance.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/kinematics/orientation_error.hpp"
#include "control/laws/law_support.hpp"

namespace motion::control {

namespace {

ForceLoopConfig force_loop_config(const ImpedanceConfig& c) {
  ForceLoopConfig f;
  f.bandwidth_rad_s = c.force_bandwidth_rad_s;
  f.offset_limit_m = c.force_offset_limit_m;
  f.offset_rate_m_s = c.force_offset_rate_m_s;
  return f;
}

bool reference_usable(const TaskReference& r, Eigen::Index task_dim) noexcept {
  return r.velocity.size() == task_dim && r.acceleration.size() == task_dim && r.pose.position_m.allFinite() &&
         r.pose.rotation.allFinite() && r.velocity.allFinite() && r.acceleration.allFinite();
}

}  // namespace

CartesianImpedance::CartesianImpedance(Kinematics& kinematics, DynamicsModel& model, const ImpedanceConfig& config)
    : kin_(kinematics),
      model_(model),
      config_(config),
      n_(model.dof()),
      m_(kinematics.task_dim()),
      inertia_(kinematics.task_dim(), model.dof(), config.max_apparent_mass_kg, config.characteristic_length_m),
      gain_limit_(kinematics.task_dim()),
      force_(force_loop_config(config)) {
  if (kinematics.dof() != model.dof()) {
    throw std::invalid_argument("impedance: the kinematics has " + std::to_string(kinematics.dof()) +
                                " joints, the dynamic model " + std::to_string(model.dof()));
  }
  validate_impedance_config(config_, m_, n_);
  for (Eigen::Index i = 0; i < m_; ++i) {
    stiffness_[i].reset(config_.axis[i].stiffness);
    damping_[i].reset(config_.axis[i].damping);
  }
  joint_form_ref_.resize(m_);
  j_.setZero(m_, n_);
  for (TaskVector* v : {&wrench_, &error_rate_, &jdot_qd_, &impedance_force_, &accel_, &static_wrench_}) v->setZero(m_);
  for (JointVector* v : {&posture_, &qdd_, &qdd0_, &qr_, &tau_, &torque_check_}) v->setZero(n_);
  mass_.setZero(n_, n_);
  coriolis_.setZero(n_, n_);
  ImpedanceTelemetry& t = telemetry_;
  for (TaskVector* v : {&t.twist, &t.error, &t.wrench_n, &t.force_target_n, &t.force_offset, &t.stiffness, &t.damping}) {
    v->setZero(m_);
  }
}

void CartesianImpedance::reset(const JointState& state) noexcept {
  force_.reset();
  for (Eigen::Index i = 0; i < m_; ++i) {
    stiffness_[i].reset(stiffness_[i].target());
    damping_[i].reset(damping_[i].target());
  }
  posture_ = state.position;
  wrench_.setZero(m_);
  saturated_ = false;
}

LawStatus CartesianImpedance::fail(JointVector& tau) noexcept {
  tau.setZero(n_);
  return LawStatus::kNonFinite;
}

LawStatus CartesianImpedance::update(const JointReference& reference, const JointState& state, double dt_s,
                                     JointVector& tau) noexcept {
  TaskReference& r = joint_form_ref_;
  if (kin_.forward(reference.position, r.pose) != KinematicsStatus::kOk ||
      kin_.jacobian(reference.position, j_) != KinematicsStatus::kOk ||
      kin_.jacobian_dot_times_qdot(reference.position, reference.velocity, jdot_qd_) != KinematicsStatus::kOk ||
      !reference.velocity.allFinite() || !reference.acceleration.allFinite()) {
    return fail(tau);
  }
  r.velocity.noalias() = j_ * reference.velocity;
  r.acceleration.noalias() = j_ * reference.acceleration;
  r.acceleration += jdot_qd_;
  posture_ = reference.position;
  return update(r, wrench_, state, dt_s, tau);
}

LawStatus CartesianImpedance::update(const TaskReference& ref, const TaskVector& wrench, const JointState& state,
                                     double dt_s, JointVector& tau) noexcept {
  const bool measured = config_.wrench_source == WrenchSource::kMeasured;
  if (!reference_usable(ref, m_) || state.position.size() != n_ || state.velocity.size() != n_ ||
      !state.position.allFinite() || !state.velocity.allFinite() || posture_.size() != n_ || !posture_.allFinite() ||
      (measured && (wrench.size() != m_ || !wrench.allFinite()))) {
    return fail(tau);
  }
  const JointVector& q = state.position;
  const JointVector& qd = state.velocity;
  ImpedanceTelemetry& t = telemetry_;
  if (kin_.forward(q, t.pose) != KinematicsStatus::kOk || kin_.jacobian(q, j_) != KinematicsStatus::kOk) {
    return fail(tau);
  }

  // x̃ and its rate against the reference moved by the force loop (Δ on translation axes).
  t.twist.noalias() = j_ * qd;
  t.error.head<3>() = t.pose.position_m - ref.pose.position_m - force_.offset();
  if (m_ == 6) t.error.tail<3>() = orientation_error(t.pose.rotation, ref.pose.rotation);
  error_rate_ = t.twist - ref.velocity;
  error_rate_.head<3>() -= force_.rate();

  model_.mass_matrix(q, mass_);
  if (!inertia_.compute(mass_, j_)) return fail(tau);

  for (Eigen::Index i = 0; i < m_; ++i) {
    t.stiffness[i] = stiffness_[i].step(dt_s);
    t.damping[i] = damping_[i].step(dt_s);
  }
  if (measured) {
    impedance_force_ = -(t.stiffness.cwiseProduct(t.error) + t.damping.cwiseProduct(error_rate_));
    t.gains_limited = false;
  } else {
    // The arm's own inertia sets the poles here: keep them inside the sampled loop's rule.
    gain_limit_.compute(t.stiffness, t.damping, inertia_.lambda_inverse(), kMaxPoleTimesPeriod / config_.period_s);
    impedance_force_.noalias() = -(gain_limit_.stiffness() * t.error);
    impedance_force_.noalias() -= gain_limit_.damping() * error_rate_;
    t.stiffness = gain_limit_.stiffness().diagonal();
    t.damping = gain_limit_.damping().diagonal();
    t.gains_limited = gain_limit_.limited();
  }

  const double wp = config_.posture_frequency_rad_s;
  qdd0_ = wp * wp * (posture_ - q) - (2.0 * config_.posture_damping_ratio * wp) * qd;

  if (measured) {
    // Inertia shaping: the task accelerates as the target with M_d, the sensed wrench cancelled.
    kin_.jacobian_dot_times_qdot(q, qd, jdot_qd_);
    for (Eigen::Index i = 0; i < m_; ++i) {
      accel_[i] = ref.acceleration[i] + (impedance_force_[i] + wrench[i]) / config_.axis[i].inertia - jdot_qd_[i];
    }
    qdd_.noalias() = inertia_.jbar() * accel_;
    qdd_.noalias() += inertia_.nullspace() * qdd0_;
    model_.inverse_dynamics(q, qd, qdd_, tau);
    tau.noalias() -= j_.transpose() * wrench;
    t.wrench_n = wrench;
  } else {
    // Passive form: the arm's own inertia and Coriolis terms act on the reference motion only.
    qr_.noalias() = inertia_.jbar() * ref.velocity;
    kin_.jacobian_dot_times_qdot(q, qr_, jdot_qd_);
    accel_ = ref.acceleration - jdot_qd_;
    qdd_.noalias() = inertia_.jbar() * accel_;
    qdd_.noalias() += inertia_.nullspace() * qdd0_;
    model_.coriolis_matrix(q, qd, coriolis_);
    model_.gravity(q, tau_);
    tau = tau_;
    tau.noalias() += mass_ * qdd_;
    tau.noalias() += coriolis_ * qr_;
    tau.noalias() += j_.transpose() * impedance_force_;
    t.wrench_n.setZero(m_);
  }
  if (!tau.allFinite()) return fail(tau);
  saturated_ = saturate(tau, config_.torque_limit_nm).any;

  if (measured) force_.update(wrench, t.stiffness, saturated_, dt_s);
  for (Eigen::Index i = 0; i < 3; ++i) {
    t.force_target_n[i] = force_.active(i) ? force_.target(i) : 0.0;
    t.force_offset[i] = force_.offset()[i];
  }
  t.inverse_condition = inertia_.inverse_condition();
  t.singularity_damped = inertia_.damped();
  return saturated_ ? LawStatus::kSaturated : LawStatus::kOk;
}

ImpedanceCheck CartesianImpedance::set_axis_gains(Eigen::Index axis, double stiffness, double damping) noexcept {
  if (axis < 0 || axis >= m_) return ImpedanceCheck::kBadAxis;
  ImpedanceAxis candidate = config_.axis[axis];
  candidate.stiffness = stiffness;
  candidate.damping = damping;
  const ImpedanceCheck check = check_axis(candidate, config_.period_s);
  if (check != ImpedanceCheck::kOk) return check;
  if (axis < 3 && config_.force_bandwidth_rad_s > candidate.natural_frequency_rad_s() / 5.0) {
    return ImpedanceCheck::kForceLoopTooFast;
  }
  stiffness_[axis].set(stiffness, config_.gain_ramp_s);
  damping_[axis].set(damping, config_.gain_ramp_s);
  return ImpedanceCheck::kOk;
}

ForceTargetResult CartesianImpedance::set_force_target(Eigen::Index axis, double force_n,
                                                       const JointVector& q) noexcept {
  ForceTargetResult result;
  if (config_.wrench_source != WrenchSource::kMeasured) {
    result.status = ImpedanceCheck::kNoSensor;
  } else if (axis < 0 || axis >= m_) {
    result.status = ImpedanceCheck::kBadAxis;
  } else if (axis >= 3) {
    result.status = ImpedanceCheck::kRotationAxis;
  } else if (!std::isfinite(force_n) || !q.allFinite() || kin_.jacobian(q, j_) != KinematicsStatus::kOk) {
    result.status = ImpedanceCheck::kNonFinite;
  }
  if (result.status != ImpedanceCheck::kOk) return result;
  // Statics of the held contact, every active target at once: τ = g(q) − Jᵀ F.
  static_wrench_.setZero(m_);
  for (Eigen::Index i = 0; i < 3; ++i) static_wrench_[i] = force_.active(i) ? force_.target(i) : 0.0;
  static_wrench_[axis] = force_n;
  model_.gravity(q, torque_check_);
  torque_check_.noalias() -= j_.transpose() * static_wrench_;
  for (Eigen::Index i = 0; i < n_; ++i) {
    if (std::abs(torque_check_[i]) > config_.torque_limit_nm[i]) {
      result.status = ImpedanceCheck::kBeyondTorqueLimits;
      result.joint = i;
      result.needed_nm = torque_check_[i];
      result.limit_nm = config_.torque_limit_nm[i];
      return result;
    }
  }
  force_.set_target(axis, force_n);
  return result;
}

void CartesianImpedance::clear_force_target(Eigen::Index axis) noexcept {
  if (axis >= 0 && axis < 3) force_.clear_target(axis);
}

}  // namespace motion::control
