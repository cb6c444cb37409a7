#include "control/laws/adaptive_ctc.hpp"
#include "control/laws/regressor.hpp"
#include "daemon/assembly/law_factory.hpp"

namespace motion::daemon {

void make_adaptive_ctc_law(const config::GroupConfig& g, const LawInputs& in, LawBundle& b) {
  control::ExtendedRegressorConfig rc;
  rc.torque_scale = g.adaptive_ctc.torque_scale;
  rc.constant_bias = g.adaptive_ctc.constant_bias;
  b.regressor = std::make_unique<control::ExtendedRegressor>(required_model(g, config::LawKind::kAdaptiveCtc, b), rc);
  control::AdaptiveCtcConfig a;
  for (std::size_t i = 0; i < g.adaptive_ctc.gains.size(); ++i) {
    a.axis[i] = {g.adaptive_ctc.gains[i].lambda_rad_s, g.adaptive_ctc.gains[i].k_nm_s};
  }
  a.adaptation_gain.setConstant(b.regressor->parameters(), g.adaptive_ctc.adaptation_gain);
  a.torque_limit_nm = in.torque_limit_nm;
  a.friction = in.friction;
  b.law = std::make_unique<control::AdaptiveCtcController>(*b.regressor, a);
}

}  // namespace motion::daemon
