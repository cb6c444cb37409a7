#include "control/flexible/egc_law.hpp"

namespace motion::control {

LawStatus EgcLaw::update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept {
  const Vec2 k_inv = arm_.stiffness().diagonal().cwiseInverse();
  const Vec2 g = arm_.gravity(x.q);
  const Vec2 gd = arm_.gravity_dot(x.q, x.qd);
  const Vec2 gdd = arm_.gravity_ddot(x.q, x.qd, x.qdd);
  const Vec2 tau_g = g + arm_.rotor_inertia().diagonal().cwiseProduct(k_inv.cwiseProduct(gdd));
  const Vec2 tau_0 = gains_.kp.cwiseProduct(ref.q - x.theta + k_inv.cwiseProduct(g)) -
                     gains_.kd.cwiseProduct(x.theta_d - k_inv.cwiseProduct(gd));
  tau = tau_g + tau_0;
  return finish(tau);
}

}  // namespace motion::control
