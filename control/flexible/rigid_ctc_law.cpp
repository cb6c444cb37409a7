#include "control/flexible/rigid_ctc_law.hpp"

namespace motion::control {

LawStatus RigidCtcLaw::update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept {
  const bool link = feedback_ == Feedback::kLink;
  const Vec2& p = link ? x.q : x.theta;
  const Vec2& v = link ? x.qd : x.theta_d;
  const Vec2 a = ref.qdd + gains_.kd.cwiseProduct(ref.qd - v) + gains_.kp.cwiseProduct(ref.q - p);
  tau = (arm_.inertia(p) + arm_.rotor_inertia()) * a + arm_.coriolis(p, v) + arm_.gravity(p);
  return finish(tau);
}

}  // namespace motion::control
