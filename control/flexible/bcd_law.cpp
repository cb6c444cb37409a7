#include "control/flexible/bcd_law.hpp"

namespace motion::control {

LawStatus BcdLaw::update(const FlexibleReference& ref, const FlexibleState& x, Vec2& tau) noexcept {
  const Vec2& c = gains_.c;
  const Vec2& g = gains_.gamma;
  const Vec2 e0 = x.q - ref.q;
  const Vec2 e1 = x.qd - ref.qd;
  const Vec2 e2 = x.qdd - ref.qdd;
  const Vec2 e3 = x.q3 - ref.q3;

  // Step 1: z1 = e, α1 = −c z1.  Step 2: z2 = ė − α1.
  const Vec2 z1 = e0;
  const Vec2 z2 = e1 + c.cwiseProduct(z1);
  const Vec2 z1d = e1;
  const Vec2 z2d = e2 + c.cwiseProduct(e1);
  const Vec2 z1dd = e2;
  const Vec2 z2dd = e3 + c.cwiseProduct(e2);
  // Step 3: α2 = α̇1 − c z2 − γ z1, z3 = ë − α2.
  const Vec2 a2 = -c.cwiseProduct(e1) - c.cwiseProduct(z2) - g.cwiseProduct(z1);
  const Vec2 a2d = -c.cwiseProduct(e2) - c.cwiseProduct(z2d) - g.cwiseProduct(z1d);
  const Vec2 a2dd = -c.cwiseProduct(e3) - c.cwiseProduct(z2dd) - g.cwiseProduct(z1dd);
  const Vec2 z3 = e2 - a2;
  const Vec2 z3d = e3 - a2d;
  // Step 4: α3 = α̇2 − c z3 − γ z2, z4 = e⁽³⁾ − α3; the control sets e⁽⁴⁾ = α̇3 − c z4 − γ z3.
  const Vec2 a3 = a2d - c.cwiseProduct(z3) - g.cwiseProduct(z2);
  const Vec2 a3d = a2dd - c.cwiseProduct(z3d) - g.cwiseProduct(z2d);
  const Vec2 z4 = e3 - a3;
  const Vec2 e4 = a3d - c.cwiseProduct(z4) - g.cwiseProduct(z3);
  const Vec2 q4 = ref.q4 + e4;

  const Mat2 b = arm_.inertia(x.q);
  const Vec2 rhs = b * q4 + 2.0 * arm_.inertia_dot(x.q, x.qd) * x.q3 + arm_.inertia_ddot(x.q, x.qd, x.qdd) * x.qdd +
                   arm_.coriolis_ddot(x.q, x.qd, x.qdd, x.q3) + arm_.gravity_ddot(x.q, x.qd, x.qdd);
  const Vec2 theta_dd = x.qdd + arm_.stiffness().diagonal().cwiseInverse().cwiseProduct(rhs);
  tau = arm_.rotor_inertia() * theta_dd + x.tau_el;
  return finish(tau);
}

}  // namespace motion::control
