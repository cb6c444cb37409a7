#include "control/compliant/compliant_force_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "control/compliant/force_experiment.hpp"

namespace motion::control {
namespace {

PoseForceLawConfig force_law_config(const CompliantForceLawConfig& c) {
  if (!(std::isfinite(c.object_stiffness_n_m) && c.object_stiffness_n_m > 0.0)) {
    throw std::invalid_argument("object_stiffness_n_m must be > 0");
  }
  PoseForceLawConfig f;
  f.sensor_compliance_m_n = c.feedforward.sensor_compliance_m_n;
  f.environment_compliance_m_n = Vec3::Constant(1.0 / c.object_stiffness_n_m);
  f.force_axes = {false, false, false};  // position until a force target is given
  f.max_speed_m_s = 1e-3;               // set with each force target (its approach speed)
  f.period_s = c.period_s;
  f.form = ContactDisplacement::kTotal;
  f.tool = c.feedforward.tool;
  return f;
}

PreviewFilter checked(const PreviewFilter& f, const char* level) {
  if (f.gain.empty() && f.past == 0 && f.future == 0) return f;
  if (f.dimension() != 3 || f.gain.size() != static_cast<std::size_t>(f.past + f.future)) {
    throw std::invalid_argument(std::string("the ") + level + " filter is not one of 3 axes");
  }
  return f;
}

}  // namespace

CompliantForceLaw::CompliantForceLaw(const CompliantForceLawConfig& config)
    : config_(config),
      end_effector_(config.end_effector_feedforward ? checked(config.feedforward.end_effector, "end-effector")
                                                    : PreviewFilter::identity(3, 0, 0)),
      robot_(checked(config.feedforward.robot_level, "robot level")),
      force_law_(force_law_config(config)),
      acceleration_(config.feedforward.tool.span, config.period_s) {
  if (!(config.impact_fraction > 0.0 && std::isfinite(config.impact_fraction))) {
    throw std::invalid_argument("impact_fraction must be > 0");
  }
  if (!config.tcp_offset_m.allFinite()) throw std::invalid_argument("the TCP offset must be finite");
  const double mass = config.feedforward.tool.mass_along_z(config.feedforward.sensor_compliance_m_n.z());
  if (!(std::isfinite(mass) && mass > 0.0)) {
    throw std::invalid_argument("the file's tool inertia implies no positive mass along z");
  }
  delay_ = end_effector_.future + robot_.future;
  targets_ = Eigen::MatrixXd::Zero(3, end_effector_.past + delay_ + 1);
  desired_ = Eigen::MatrixXd::Zero(3, robot_.past + robot_.future + 1);
  filtered_.setZero(3);
  command_.resize(3);
  tracked_.resize(3);
  JointState rest;
  rest.resize(3);
  reset(rest);
}

void CompliantForceLaw::shift_in(Eigen::MatrixXd& window, const Vec3& newest) noexcept {
  const Eigen::Index last = window.cols() - 1;
  for (Eigen::Index c = 0; c < last; ++c) window.col(c) = window.col(c + 1);
  window.col(last) = newest;
}

void CompliantForceLaw::reset(const JointState& state) noexcept {
  const Vec3 q = state.position.head<3>();
  const Vec3 arm = q + config_.tcp_offset_m;
  targets_.colwise() = arm;
  desired_.colwise() = q;
  still_cycles_ = targets_.cols() + desired_.cols();
  target_ = arm;
  force_ = {};
  releasing_ = {};
  desired_force_.setZero();
  for (int i = 0; i < 3; ++i) force_law_.set_force_axis(i, false, 0.0);
  force_law_.reset(arm);
  acceleration_.reset(arm);
  command_.position = q;
  command_.velocity.setZero(3);
  command_.acceleration.setZero(3);
  previous_command_ = q;
  tracked_.position = q;
  tracked_.velocity.setZero(3);
  tracked_.acceleration.setZero(3);
}

LawStatus CompliantForceLaw::update(const JointReference& reference, const JointState& state, double dt_s,
                                    JointVector& tau_nm) noexcept {
  tau_nm.setZero(3);
  const Vec3 q_ref = reference.position.head<3>();
  const Vec3 q = state.position.head<3>();
  if (!q_ref.allFinite() || !q.allFinite() || !(dt_s > 0.0)) return LawStatus::kNonFinite;

  // The path: this cycle's reference is the newest sample; one new x_d at the robot filter's
  // horizon, then the robot filter's output for now.
  const Vec3 newest = q_ref + config_.tcp_offset_m;
  still_cycles_ = newest == targets_.col(targets_.cols() - 1) ? still_cycles_ + 1 : 0;
  shift_in(targets_, newest);
  const Eigen::Index span = end_effector_.past + end_effector_.future + 1;
  end_effector_.apply_window(targets_.middleCols(robot_.future, span), filtered_);
  shift_in(desired_, filtered_.head<3>() - config_.tcp_offset_m);
  robot_.apply_window(desired_, filtered_);
  target_ = targets_.col(end_effector_.past);

  // The force law on the measured arm and displacement (a non-finite reading holds its command).
  const Vec3 arm = q + config_.tcp_offset_m;
  force_law_.update(arm, displacement_, acceleration_.update(arm), target_, desired_force_, out_);

  const double step = force_law_.config().max_speed_m_s * dt_s;
  Vec3 q_c;
  for (int i = 0; i < 3; ++i) {
    const auto a = static_cast<std::size_t>(i);
    const double free = filtered_[i];
    if (force_[a]) {
      q_c[i] = out_.command_m[i] - config_.tcp_offset_m[i];
    } else if (releasing_[a]) {
      q_c[i] = previous_command_[i] + std::clamp(free - previous_command_[i], -step, step);
      releasing_[a] = q_c[i] != free;
    } else {
      q_c[i] = free;
    }
  }
  command_.position = q_c;
  command_.velocity = (q_c - previous_command_) / dt_s;
  previous_command_ = q_c;
  // What the axes track: the delayed path, and on an axis under force (or on its way back) the
  // force law's own command, which leaves the path on purpose.
  Vec3 tracked = target_ - config_.tcp_offset_m;
  for (int i = 0; i < 3; ++i) {
    const auto a = static_cast<std::size_t>(i);
    if (force_[a] || releasing_[a]) tracked[i] = q_c[i];
  }
  tracked_.velocity = (tracked - tracked_.position.head<3>()) / dt_s;
  tracked_.position = tracked;
  return q_c.allFinite() ? LawStatus::kOk : LawStatus::kNonFinite;
}

ImpedanceCheck CompliantForceLaw::set_force_target(Eigen::Index axis, double force_n) noexcept {
  if (axis < 0 || axis >= 3) return ImpedanceCheck::kBadAxis;
  if (!std::isfinite(force_n)) return ImpedanceCheck::kNonFinite;
  if (force_n == 0.0) return ImpedanceCheck::kNonPositive;
  const auto a = static_cast<std::size_t>(axis);
  if (!force_[a]) {
    force_law_.set_force_axis(static_cast<int>(axis), true, previous_command_[axis] + config_.tcp_offset_m[axis]);
  }
  force_[a] = true;
  releasing_[a] = false;
  desired_force_[axis] = force_n;
  // The slowest approach any active target asks for (control/compliant/force_experiment.hpp).
  const double mass = config_.feedforward.tool.mass_along_z(config_.feedforward.sensor_compliance_m_n.z());
  double speed = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (force_[static_cast<std::size_t>(i)]) {
      speed = std::min(speed, approach_speed(desired_force_[i], config_.impact_fraction, config_.object_stiffness_n_m, mass));
    }
  }
  force_law_.set_max_speed(speed);
  return ImpedanceCheck::kOk;
}

ImpedanceCheck CompliantForceLaw::clear_force_target(Eigen::Index axis) noexcept {
  if (axis < 0 || axis >= 3) return ImpedanceCheck::kBadAxis;
  const auto a = static_cast<std::size_t>(axis);
  if (force_[a]) releasing_[a] = true;
  force_[a] = false;
  desired_force_[axis] = 0.0;
  force_law_.set_force_axis(static_cast<int>(axis), false, 0.0);
  return ImpedanceCheck::kOk;
}

}  // namespace motion::control
