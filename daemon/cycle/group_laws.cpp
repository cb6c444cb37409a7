// The group's laws: switching between the prepared ones, PID's gains, and what the Cartesian
// impedance takes from the cycle (the sensed wrench) and gives back (its commands, telemetry).
#include <Eigen/Geometry>

#include "control/environment/wrench.hpp"
#include "control/laws/pid.hpp"
#include "daemon/cycle/axis_group.hpp"

namespace motion::daemon {

namespace {

/// The event value of a refused impedance command: −300 − the law's ImpedanceCheck, and −299
/// when the active law is not the impedance.
constexpr double kNotImpedance = -299.0;
double refusal(control::ImpedanceCheck check) noexcept { return -300.0 - static_cast<double>(check); }

}  // namespace

void AxisGroup::set_law(const GroupCommand& c, rt::EventSink& events) noexcept {
  if (state_ != GroupState::kDisabled || c.law_index >= laws_.size()) {
    reject(c, static_cast<double>(state_), events);
    return;
  }
  active_law_ = c.law_index;
  law_ = laws_[active_law_].law.get();
  law_->reset(state_estimate_);
}

void AxisGroup::set_gains(const GroupCommand& c, rt::EventSink& events) noexcept {
  auto* pid = dynamic_cast<control::PidController*>(law_);  // no allocation; set-gains is PID's
  if (pid == nullptr) {
    reject(c, static_cast<double>(state_), events);
    return;
  }
  control::PidConfig cfg = pid->config();
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    if ((c.axis_mask >> i) & 1u) {
      cfg.axis[i].kp = c.gains.kp;
      cfg.axis[i].ki = c.gains.ki;
      cfg.axis[i].kd = c.gains.kd;
      cfg.axis[i].kaw = c.gains.kaw;
    }
  }
  if (!pid->set_gains(cfg)) reject(c, static_cast<double>(state_), events);
}

void AxisGroup::compliant_command(control::CompliantForceLaw& law, const GroupCommand& c, rt::EventSink& events) noexcept {
  const auto axis = static_cast<Eigen::Index>(c.task_axis);
  control::ImpedanceCheck check = control::ImpedanceCheck::kOk;
  switch (c.type) {
    case GroupCommand::Type::kForceTarget:
      // A force target presses from where the group tracks; never while disabled or stopping.
      if (state_ != GroupState::kEnabled) {
        reject(c, static_cast<double>(state_), events);
        return;
      }
      check = law.set_force_target(axis, c.force_n);
      break;
    case GroupCommand::Type::kForceClear: check = law.clear_force_target(axis); break;
    default: reject(c, kNotImpedance, events); return;  // its stiffness is the sensor's, not a gain
  }
  if (check != control::ImpedanceCheck::kOk) reject(c, refusal(check), events);
}

const control::JointReference& AxisGroup::position_target() const noexcept {
  const control::CompliantForceLaw* law = laws_[active_law_].compliant;
  return law != nullptr && controlling_ ? law->command() : reference_.reference();
}

bool AxisGroup::law_at_rest() const noexcept {
  const control::CompliantForceLaw* law = laws_[active_law_].compliant;
  return law == nullptr || !controlling_ || law->at_rest();
}

const control::JointReference& AxisGroup::tracked_reference() const noexcept {
  const control::CompliantForceLaw* law = laws_[active_law_].compliant;
  return law != nullptr && controlling_ ? law->tracked() : reference_.reference();
}

void AxisGroup::impedance_command(const GroupCommand& c, rt::EventSink& events) noexcept {
  if (control::CompliantForceLaw* compliant = laws_[active_law_].compliant) {
    compliant_command(*compliant, c, events);
    return;
  }
  control::CartesianImpedance* law = laws_[active_law_].impedance;
  if (law == nullptr) {
    reject(c, kNotImpedance, events);
    return;
  }
  const auto axis = static_cast<Eigen::Index>(c.task_axis);
  control::ImpedanceCheck check = control::ImpedanceCheck::kOk;
  switch (c.type) {
    case GroupCommand::Type::kImpedanceGains: check = law->set_axis_gains(axis, c.stiffness, c.damping); break;
    case GroupCommand::Type::kForceTarget:
      check = law->set_force_target(axis, c.force_n, state_estimate_.position).status;
      break;
    case GroupCommand::Type::kForceClear:
      if (axis < 0 || axis >= 3) check = control::ImpedanceCheck::kBadAxis;
      else law->clear_force_target(axis);
      break;
    default: return;
  }
  if (check != control::ImpedanceCheck::kOk) reject(c, refusal(check), events);
}

void AxisGroup::feed_law() noexcept {
  if (control::CompliantForceLaw* compliant = laws_[active_law_].compliant) {
    // A stale reading leaves the last displacement with the law.
    if (displacement_ != nullptr && displacement_->fresh) {
      control::Vec6 s;
      for (int k = 0; k < 6; ++k) s[k] = displacement_->s[static_cast<std::size_t>(k)];
      compliant->set_displacement(s);
    }
    return;
  }
  control::CartesianImpedance* law = laws_[active_law_].impedance;
  if (law == nullptr) return;
  // A fresh reading, in base axes about the tool point (the sensor's origin is the tool point
  // and its axes the tool's); a stale one leaves the last reading with the law.
  if (wrench_ != nullptr && wrench_->fresh && tcp_valid_) {
    control::Wrench reading;
    for (int k = 0; k < 3; ++k) {
      reading.force_n[k] = wrench_->force_n[static_cast<std::size_t>(k)];
      reading.torque_nm[k] = wrench_->torque_nm[static_cast<std::size_t>(k)];
    }
    control::tool_wrench_from_sensor(reading, tcp_, Eigen::Isometry3d::Identity(), law->task_dim(), measured_wrench_);
    law->set_measured_wrench(measured_wrench_);
  }
}

void AxisGroup::fill_tool_sample(CycleSample& s) const noexcept {
  const Eigen::Quaterniond q(tcp_.rotation);
  const double quaternion[4] = {q.w(), q.x(), q.y(), q.z()};
  for (std::size_t k = 0; k < 3; ++k) s.tcp_m[k] = tcp_valid_ ? tcp_.position_m[static_cast<Eigen::Index>(k)] : CycleSample::kNoTcp;
  for (std::size_t k = 0; k < 4; ++k) s.tcp_quaternion[k] = tcp_valid_ ? quaternion[k] : CycleSample::kNoTcp;
  const control::CartesianImpedance* law = laws_[active_law_].impedance;
  s.impedance = law != nullptr || laws_[active_law_].compliant != nullptr;
  if (const control::CompliantForceLaw* compliant = laws_[active_law_].compliant) {
    // The sensed contact force f̂ and the force targets, in the impedance's fields.
    for (Eigen::Index k = 0; k < 6; ++k) s.wrench[static_cast<std::size_t>(k)] = k < 3 ? compliant->sensed_force()[k] : 0.0;
    for (Eigen::Index k = 0; k < 3; ++k) {
      s.force_target_n[static_cast<std::size_t>(k)] = compliant->force_active(k) ? compliant->force_target(k) : CycleSample::kNoTcp;
    }
    return;
  }
  if (law == nullptr) return;
  const control::ImpedanceTelemetry& t = law->telemetry();
  for (Eigen::Index k = 0; k < 6; ++k) {
    const bool has = k < t.wrench_n.size();
    s.wrench[static_cast<std::size_t>(k)] = has ? t.wrench_n[k] : 0.0;
  }
  for (Eigen::Index k = 0; k < 3; ++k) {
    s.force_target_n[static_cast<std::size_t>(k)] = law->force_loop().active(k) ? law->force_loop().target(k) : CycleSample::kNoTcp;
  }
}

}  // namespace motion::daemon
