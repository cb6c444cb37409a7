#include "control/flexible/pba_law.hpp"

namespace motion::control {

LawStatus PbaLaw::update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept {
  const Vec2 e = x.q - ref.q;
  const Vec2 ed = x.qd - ref.qd;
  const Vec2 edd = x.qdd - ref.qdd;
  const Vec2 e3 = x.q3 - ref.q3;
  const Vec2& kp = gains_.kp;
  const Vec2& kd = gains_.kd;
  const Vec2 r0 = ref.qdd - kd.cwiseProduct(ed) - kp.cwiseProduct(e);
  const Vec2 r1 = ref.q3 - kd.cwiseProduct(edd) - kp.cwiseProduct(ed);
  const Vec2 r2 = ref.q4 - kd.cwiseProduct(e3) - kp.cwiseProduct(edd);

  const Mat2 m = arm_.inertia(x.q);
  const Mat2 md = arm_.inertia_dot(x.q, x.qd);
  const Mat2 mdd = arm_.inertia_ddot(x.q, x.qd, x.qdd);
  const Mat2 c = arm_.coriolis_matrix(x.q, x.qd);
  const Mat2 cd = arm_.coriolis_matrix_dot(x.q, x.qd, x.qdd);
  const Mat2 cdd = arm_.coriolis_matrix_ddot(x.q, x.qd, x.qdd, x.q3);

  const Vec2 y = m * r0 + c * ref.qd + arm_.gravity(x.q);
  const Vec2 yd = md * r0 + m * r1 + cd * ref.qd + c * ref.qdd + arm_.gravity_dot(x.q, x.qd);
  const Vec2 ydd = mdd * r0 + 2.0 * md * r1 + m * r2 + cdd * ref.qd + 2.0 * cd * ref.qdd + c * ref.q3 +
                   arm_.gravity_ddot(x.q, x.qd, x.qdd);
  const Vec2 k_inv = arm_.stiffness().diagonal().cwiseInverse();
  const Vec2 theta_ref = ref.q + k_inv.cwiseProduct(y);
  const Vec2 theta_ref_d = ref.qd + k_inv.cwiseProduct(yd);
  const Vec2 theta_ref_dd = ref.qdd + k_inv.cwiseProduct(ydd);

  const Vec2 u = gains_.j_theta.cwiseProduct(theta_ref_dd) + y - gains_.k_theta.cwiseProduct(x.theta - theta_ref) -
                 gains_.d_theta.cwiseProduct(x.theta_d - theta_ref_d);
  const Vec2 ratio = arm_.rotor_inertia().diagonal().cwiseQuotient(gains_.j_theta);
  tau = ratio.cwiseProduct(u) + (Vec2::Ones() - ratio).cwiseProduct(x.tau_el);
  return finish(tau);
}

}  // namespace motion::control
