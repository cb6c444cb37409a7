#include "control/flexible/spm_law.hpp"

namespace motion::control {

LawStatus SpmLaw::update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept {
  const Vec2 v = ref.qdd + gains_.kd.cwiseProduct(ref.qd - x.qd) + gains_.kp.cwiseProduct(ref.q - x.q);
  const Mat2 s = arm_.inertia(x.q) + arm_.rotor_inertia();
  const Vec2 tau_slow = s * v + arm_.coriolis(x.q, x.qd) + arm_.gravity(x.q);
  const Vec2 z_bar = tau_slow - arm_.rotor_inertia() * v;
  const Vec2 tau_fast = gains_.kp_tau.cwiseProduct(z_bar - x.tau_el) - gains_.kd_tau.cwiseProduct(x.tau_el_d);
  tau = tau_slow + tau_fast;
  return finish(tau);
}

}  // namespace motion::control
