// The command thread's checks of a command against the daemon's state, before it is queued:
// the identification run, the interaction laws' commands, and whether the state allows it.
#include "daemon/service/dds_link.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "config/config.hpp"
#include "daemon/assembly/law_factory.hpp"
#include "daemon/service/identification_setup.hpp"
#include "dds/command_types.hpp"

namespace motion::daemon {

std::string DdsLink::check_identify(const dds::Command& command, dds::RejectReason& reason) {
  reason = dds::RejectReason::kWrongState;
  if (!identification_) return no_identification_;
  if (std::string why = identification_->busy(); !why.empty()) return why;
  reason = dds::RejectReason::kMalformed;
  return output_path_refusal(command.path.data());
}

std::string DdsLink::check_impedance(const dds::Command& command) {
  {
    std::lock_guard<std::mutex> lock(reference_mutex_);
    const config::LawKind law = checked_law_index_ < laws_.size() ? laws_[checked_law_index_] : laws_.front();
    // The compliant force law's own rule (control::CompliantForceLaw::set_force_target): a
    // target is a force the object exerts, never zero (clearing is its own command).
    if (law == config::LawKind::kCompliantForce) {
      if (command.kind == dds::CommandKind::kForceTarget && command.force_n == 0.0) {
        return "force refused on " + std::string(control::task_axis_name(static_cast<Eigen::Index>(command.task_axis))) +
               ": a target of 0 N (clear it with --target off)";
      }
      return {};
    }
  }
  if (!impedance_checker_ || impedance_checker_->impedance == nullptr) return {};
  control::CartesianImpedance& law = *impedance_checker_->impedance;
  const auto axis = static_cast<Eigen::Index>(command.task_axis);
  const char* name = control::task_axis_name(axis);
  if (command.kind == dds::CommandKind::kImpedanceGains) {
    const control::ImpedanceCheck check = law.set_axis_gains(axis, command.stiffness, command.damping);
    if (check == control::ImpedanceCheck::kOk) return {};
    std::string why = "impedance set refused on " + std::string(name) + ": " + control::to_string(check);
    if (check == control::ImpedanceCheck::kTooFastForPeriod && static_cast<std::size_t>(axis) < impedance_inertia_.size()) {
      const control::ImpedanceAxis a{impedance_inertia_[static_cast<std::size_t>(axis)], command.damping, command.stiffness};
      why += " (rho*T = " + std::to_string(control::fastest_pole_bound_rad_s(a) * law.config().period_s) + " with inertia " +
             std::to_string(a.inertia) + ")";
    }
    return why;
  }
  if (command.kind == dds::CommandKind::kForceClear) law.clear_force_target(axis);  // as the cycle will
  if (command.kind != dds::CommandKind::kForceTarget) return {};
  control::JointVector q;
  {
    std::lock_guard<std::mutex> lock(reference_mutex_);
    if (!have_reference_) return "the group's position is not known yet";
    q = last_position_;
  }
  const control::ForceTargetResult r = law.set_force_target(axis, command.force_n, q);
  if (r.status == control::ImpedanceCheck::kOk) return {};
  std::string why = "force refused on " + std::string(name) + ": " + control::to_string(r.status);
  if (r.status == control::ImpedanceCheck::kBeyondTorqueLimits && r.joint >= 0 &&
      static_cast<std::size_t>(r.joint) < axis_names_.size()) {
    why += ": joint " + axis_names_[static_cast<std::size_t>(r.joint)] + " would need " + std::to_string(r.needed_nm) +
           " N m, its limit is " + std::to_string(r.limit_nm) + " N m";
  }
  return why;
}

std::string DdsLink::check_state(const dds::Command& command) {
  if (command.kind == dds::CommandKind::kMoveCartesian) return kinematics_ ? std::string() : no_kinematics_;
  const bool impedance = command.kind == dds::CommandKind::kImpedanceGains ||
                         command.kind == dds::CommandKind::kForceTarget || command.kind == dds::CommandKind::kForceClear;
  if (command.kind != dds::CommandKind::kSetGains && !impedance) return {};
  std::lock_guard<std::mutex> lock(reference_mutex_);
  const config::LawKind law = checked_law_index_ < laws_.size() ? laws_[checked_law_index_] : laws_.front();
  if (impedance) {
    if (law == config::LawKind::kImpedance) return {};
    // The compliant force law takes force targets; its stiffness is the sensor's, not a gain.
    if (law == config::LawKind::kCompliantForce && command.kind != dds::CommandKind::kImpedanceGains) return {};
    return std::string(dds::command_kind_name(command.kind)) + " refused: the law in use is " +
           std::string(config::word_of(law)) + ", not impedance" +
           (impedance_checker_ ? " (set-law impedance first, while disabled)" : "");
  }
  if (law == config::LawKind::kPid) return {};
  return "set-gains refused: the law in use is " + std::string(config::word_of(law)) +
         ", and gains are PID's (set-law pid first, while disabled)";
}

}  // namespace motion::daemon
