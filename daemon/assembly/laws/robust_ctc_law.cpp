#include "control/laws/regressor.hpp"
#include "control/laws/robust_ctc.hpp"
#include "daemon/assembly/law_factory.hpp"

namespace motion::daemon {

void make_robust_ctc_law(const config::GroupConfig& g, const LawInputs& in, LawBundle& b) {
  b.regressor = std::make_unique<control::ExtendedRegressor>(required_model(g, config::LawKind::kRobustCtc, b),
                                                             control::ExtendedRegressorConfig{});
  control::RobustCtcConfig r;
  for (std::size_t i = 0; i < g.robust_ctc.gains.size(); ++i) {
    r.axis[i] = {g.robust_ctc.gains[i].lambda_rad_s, g.robust_ctc.gains[i].k_nm_s};
  }
  r.rho = g.robust_ctc.rho;
  r.epsilon = g.robust_ctc.epsilon;
  r.torque_limit_nm = in.torque_limit_nm;
  r.friction = in.friction;
  b.law = std::make_unique<control::RobustCtcController>(*b.regressor, r);
}

}  // namespace motion::daemon
