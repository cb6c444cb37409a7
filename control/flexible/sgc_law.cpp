#include "control/flexible/sgc_law.hpp"

namespace motion::control {

LawStatus SgcLaw::update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept {
  const Vec2 g = arm_.gravity(ref.q);
  const Vec2 theta_d = ref.q + arm_.stiffness().diagonal().cwiseInverse().cwiseProduct(g);
  tau = gains_.kp.cwiseProduct(theta_d - x.theta) - gains_.kd.cwiseProduct(x.theta_d) + g;
  return finish(tau);
}

}  // namespace motion::control
