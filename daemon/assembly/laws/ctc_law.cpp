#include "control/laws/computed_torque.hpp"
#include "daemon/assembly/law_factory.hpp"

namespace motion::daemon {

void make_ctc_law(const config::GroupConfig& g, const LawInputs& in, LawBundle& b) {
  control::CtcConfig ctc;
  ctc.torque_limit_nm = in.torque_limit_nm;
  ctc.friction = in.friction;
  for (std::size_t i = 0; i < g.ctc.gains.size(); ++i) {
    ctc.axis[i] = {g.ctc.gains[i].natural_frequency_rad_s, g.ctc.gains[i].damping_ratio};
  }
  b.law = std::make_unique<control::ComputedTorqueController>(required_model(g, config::LawKind::kCtc, b), ctc);
}

}  // namespace motion::daemon
