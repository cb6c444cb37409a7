#include "control/laws/pid.hpp"
#include "daemon/assembly/law_factory.hpp"

namespace motion::daemon {
namespace {

control::AntiWindup anti_windup(config::AntiWindupKind kind) {
  switch (kind) {
    case config::AntiWindupKind::kNone: return control::AntiWindup::kNone;
    case config::AntiWindupKind::kConditional: return control::AntiWindup::kConditional;
    case config::AntiWindupKind::kBackCalculation: return control::AntiWindup::kBackCalculation;
  }
  return control::AntiWindup::kBackCalculation;
}

}  // namespace

void make_pid_law(const config::GroupConfig& g, const LawInputs& in, LawBundle& b) {
  control::PidConfig pid;
  pid.torque_limit_nm = in.torque_limit_nm;
  pid.anti_windup = anti_windup(g.pid.anti_windup);
  pid.gravity_feedforward = g.pid.gravity_feedforward && b.model != nullptr;
  pid.friction = in.friction;
  for (std::size_t i = 0; i < g.pid.gains.size(); ++i) {
    const auto& k = g.pid.gains[i];
    pid.axis[i].kp = k.kp;
    pid.axis[i].ki = k.ki;
    pid.axis[i].kd = k.kd;
    pid.axis[i].kaw = k.kaw;
  }
  b.law = std::make_unique<control::PidController>(static_cast<Eigen::Index>(g.axes.size()), pid, b.model.get());
}

}  // namespace motion::daemon
