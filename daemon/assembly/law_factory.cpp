#include "daemon/assembly/law_factory.hpp"

#include <stdexcept>

#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/group_model.hpp"

namespace motion::daemon {

LawInputs law_inputs(const config::Config& c, const config::GroupConfig& g) {
  LawInputs in;
  in.torque_limit_nm.setZero(static_cast<Eigen::Index>(g.axes.size()));
  in.friction.enabled = g.friction_feedforward;
  for (std::size_t i = 0; i < g.axes.size(); ++i) {
    const auto& a = find_axis(c, g.axes[i]);
    in.torque_limit_nm[static_cast<Eigen::Index>(i)] = a.torque_limit_nm;
    in.friction.friction.joint[i] = {a.friction.coulomb_nm, a.friction.static_nm, a.friction.stribeck_velocity_rad_s,
                                     a.friction.viscous_nm_s, 0.01};
  }
  // A group with its own model file feeds forward the friction that file states, not the
  // axes' (which is the simulated plant's truth).
  if (g.friction_feedforward) {
    if (auto f = model_friction(c, g)) in.friction.friction = *f;
  }
  return in;
}

control::DynamicsModel& required_model(const config::GroupConfig& g, config::LawKind law, LawBundle& b) {
  if (!b.model) {
    throw std::runtime_error("group '" + g.name + "': law '" + std::string(config::word_of(law)) +
                             "' needs a model: its axes must be exactly one simulated bus's axes, in order, or on a "
                             "CANopen bus the axes of a bus with a robot (plant: chain or delta3), or each give inertia_kgm2");
  }
  return *b.model;
}

LawBundle make_law(const config::Config& c, const config::GroupConfig& g, config::LawKind law,
                   std::unique_ptr<control::DynamicsModel> model) {
  const LawInputs in = law_inputs(c, g);
  LawBundle b;
  b.model = std::move(model);
  try {
    switch (law) {
      case config::LawKind::kPid: make_pid_law(g, in, b); break;
      case config::LawKind::kCtc: make_ctc_law(g, in, b); break;
      case config::LawKind::kRobustCtc: make_robust_ctc_law(g, in, b); break;
      case config::LawKind::kAdaptiveCtc: make_adaptive_ctc_law(g, in, b); break;
      case config::LawKind::kImpedance: make_impedance_law(c, g, in, b); break;
      case config::LawKind::kCompliantForce: make_compliant_force_law(c, g, b); break;
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("group '" + g.name + "': law '" + std::string(config::word_of(law)) + "': " + e.what());
  }
  if (!b.law) throw std::runtime_error("group '" + g.name + "': unknown law");
  return b;
}

}  // namespace motion::daemon
