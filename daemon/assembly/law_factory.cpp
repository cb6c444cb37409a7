#include "daemon/assembly/law_factory.hpp"

#include <stdexcept>

#include "control/laws/adaptive_ctc.hpp"
#include "control/laws/computed_torque.hpp"
#include "control/laws/pid.hpp"
#include "control/laws/robust_ctc.hpp"

namespace motion::daemon {
namespace {

const config::AxisConfig& axis_named(const config::Config& c, const std::string& name) {
  for (const auto& a : c.axes) {
    if (a.name == name) return a;
  }
  throw std::runtime_error("axis '" + name + "' is not defined");
}

control::AntiWindup anti_windup(const std::string& name) {
  if (name == "none") return control::AntiWindup::kNone;
  if (name == "conditional") return control::AntiWindup::kConditional;
  return control::AntiWindup::kBackCalculation;
}

struct GroupAxes {
  control::JointVector torque_limit;
  control::JointFriction friction;
};

GroupAxes group_axes(const config::Config& c, const config::GroupConfig& g) {
  GroupAxes out;
  out.torque_limit.setZero(static_cast<Eigen::Index>(g.axes.size()));
  for (std::size_t i = 0; i < g.axes.size(); ++i) {
    const auto& a = axis_named(c, g.axes[i]);
    out.torque_limit[static_cast<Eigen::Index>(i)] = a.torque_limit_nm;
    out.friction.joint[i] = {a.friction.coulomb_nm, a.friction.static_nm, a.friction.stribeck_velocity_rad_s,
                             a.friction.viscous_nm_s, 0.01};
  }
  return out;
}

control::FrictionFeedforwardConfig friction_feedforward(const config::GroupConfig& g, const GroupAxes& axes) {
  control::FrictionFeedforwardConfig f;
  f.enabled = g.friction_feedforward;
  f.friction = axes.friction;
  return f;
}

template <typename Config>
void passivity_gains(const std::vector<config::PassivityGainsConfig>& gains, Config& out) {
  for (std::size_t i = 0; i < gains.size(); ++i) out.axis[i] = {gains[i].lambda_rad_s, gains[i].k_nm_s};
}

}  // namespace

LawBundle make_law(const config::Config& c, const config::GroupConfig& g, std::unique_ptr<control::DynamicsModel> model) {
  const auto n = static_cast<Eigen::Index>(g.axes.size());
  const GroupAxes axes = group_axes(c, g);
  LawBundle b;
  b.model = std::move(model);
  const auto need_model = [&]() -> control::DynamicsModel& {
    if (!b.model) {
      throw std::runtime_error("group '" + g.name + "': law '" + g.law +
                               "' needs a model: its axes must be exactly one simulated bus's axes, in order, or on a "
                               "CANopen bus the axes of a bus with a robot (plant: chain), or each give inertia_kgm2");
    }
    return *b.model;
  };
  try {
    if (g.law == "pid") {
      control::PidConfig pid;
      pid.torque_limit_nm = axes.torque_limit;
      pid.anti_windup = anti_windup(g.pid.anti_windup);
      pid.gravity_feedforward = g.pid.gravity_feedforward && b.model != nullptr;
      pid.friction = friction_feedforward(g, axes);
      for (std::size_t i = 0; i < g.pid.gains.size(); ++i) {
        const auto& k = g.pid.gains[i];
        pid.axis[i].kp = k.kp;
        pid.axis[i].ki = k.ki;
        pid.axis[i].kd = k.kd;
        pid.axis[i].kaw = k.kaw;
      }
      b.law = std::make_unique<control::PidController>(n, pid, b.model.get());
    } else if (g.law == "ctc") {
      control::CtcConfig ctc;
      ctc.torque_limit_nm = axes.torque_limit;
      ctc.friction = friction_feedforward(g, axes);
      for (std::size_t i = 0; i < g.ctc.gains.size(); ++i) {
        ctc.axis[i] = {g.ctc.gains[i].natural_frequency_rad_s, g.ctc.gains[i].damping_ratio};
      }
      b.law = std::make_unique<control::ComputedTorqueController>(need_model(), ctc);
    } else if (g.law == "robust_ctc" || g.law == "adaptive_ctc") {
      control::ExtendedRegressorConfig rc;
      if (g.law == "adaptive_ctc") {
        rc.torque_scale = g.adaptive_ctc.torque_scale;
        rc.constant_bias = g.adaptive_ctc.constant_bias;
      }
      b.regressor = std::make_unique<control::ExtendedRegressor>(need_model(), rc);
      if (g.law == "robust_ctc") {
        control::RobustCtcConfig r;
        passivity_gains(g.robust_ctc.gains, r);
        r.rho = g.robust_ctc.rho;
        r.epsilon = g.robust_ctc.epsilon;
        r.torque_limit_nm = axes.torque_limit;
        r.friction = friction_feedforward(g, axes);
        b.law = std::make_unique<control::RobustCtcController>(*b.regressor, r);
      } else {
        control::AdaptiveCtcConfig a;
        passivity_gains(g.adaptive_ctc.gains, a);
        a.adaptation_gain.setConstant(b.regressor->parameters(), g.adaptive_ctc.adaptation_gain);
        a.torque_limit_nm = axes.torque_limit;
        a.friction = friction_feedforward(g, axes);
        b.law = std::make_unique<control::AdaptiveCtcController>(*b.regressor, a);
      }
    } else {
      throw std::runtime_error("unknown law");
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("group '" + g.name + "': law '" + g.law + "': " + e.what());
  }
  return b;
}

}  // namespace motion::daemon
