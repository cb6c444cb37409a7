#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include "control/models/two_link_arm.hpp"

namespace motion::control {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

/// The reduced elastic-joint model of the study's 2-link arm, eq. (3):
///   link side   B(q) q̈ + c(q, q̇) + G(q) = K (θ − q)
///   motor side  J θ̈ + K (θ − q) = τ
/// with B, c, G of the rigid arm taken from the Lagrangian (TwoLinkArm without rotors; the
/// study's printed B11 = a1 + a3 cos q2 and c lack a factor 2 that energy conservation needs),
/// J = diag(Jm1, Jm2) and K = diag(K1, K2). Everything here is closed form, allocation-free and
/// RT-safe. The time derivatives are along a motion with the given link derivatives.
struct ElasticArmParams {
  TwoLinkParams arm{};
  double k1 = 1000.0;  ///< joint 1 stiffness (N m / rad)
  double k2 = 1000.0;  ///< joint 2 stiffness (N m / rad)
};

/// Link derivatives up to the fourth at one instant (rad, rad/s, ..., rad/s⁴).
struct LinkDerivatives {
  Vec2 q = Vec2::Zero();
  Vec2 qd = Vec2::Zero();
  Vec2 qdd = Vec2::Zero();
  Vec2 q3 = Vec2::Zero();
  Vec2 q4 = Vec2::Zero();
};

class ElasticArm {
 public:
  /// Throws std::invalid_argument unless both stiffnesses are finite and > 0.
  explicit ElasticArm(const ElasticArmParams& params = {});

  const ElasticArmParams& params() const noexcept { return p_; }
  const Mat2& stiffness() const noexcept { return k_; }
  const Mat2& rotor_inertia() const noexcept { return j_; }

  /// B(q), Ḃ, B̈ (link inertia without rotors).
  Mat2 inertia(const Vec2& q) const noexcept;
  Mat2 inertia_dot(const Vec2& q, const Vec2& qd) const noexcept;
  Mat2 inertia_ddot(const Vec2& q, const Vec2& qd, const Vec2& qdd) const noexcept;

  /// The Coriolis/centrifugal matrix C(q, q̇) with c = C q̇ and Ḃ − 2C skew, and its derivatives.
  Mat2 coriolis_matrix(const Vec2& q, const Vec2& qd) const noexcept;
  Mat2 coriolis_matrix_dot(const Vec2& q, const Vec2& qd, const Vec2& qdd) const noexcept;
  Mat2 coriolis_matrix_ddot(const Vec2& q, const Vec2& qd, const Vec2& qdd, const Vec2& q3) const noexcept;

  /// c(q, q̇) = C q̇ and its first two time derivatives.
  Vec2 coriolis(const Vec2& q, const Vec2& qd) const noexcept;
  Vec2 coriolis_dot(const Vec2& q, const Vec2& qd, const Vec2& qdd) const noexcept;
  Vec2 coriolis_ddot(const Vec2& q, const Vec2& qd, const Vec2& qdd, const Vec2& q3) const noexcept;

  /// G(q) and its first two time derivatives.
  Vec2 gravity(const Vec2& q) const noexcept;
  Vec2 gravity_dot(const Vec2& q, const Vec2& qd) const noexcept;
  Vec2 gravity_ddot(const Vec2& q, const Vec2& qd, const Vec2& qdd) const noexcept;
  /// Potential energy whose gradient is G (J).
  double potential(const Vec2& q) const noexcept;

  /// q̈ and θ̈ of the plant under motor torque τ.
  void accelerations(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d, const Vec2& tau,
                     Vec2& qdd, Vec2& theta_dd) const noexcept;

  /// Link derivatives implied by the state (q, q̇, θ, θ̇): q̈ and q⁽³⁾ from the link equation and
  /// its derivative; q⁽⁴⁾ as well, which also needs τ (through θ̈).
  LinkDerivatives link_derivatives(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d,
                                   const Vec2& tau) const noexcept;

  /// Motor position of the static equilibrium with the link at q: θ = q + K⁻¹ G(q).
  Vec2 equilibrium_motor(const Vec2& q) const noexcept;
  /// Link position of the static equilibrium with the motor held at θ (Newton on G(q) + K(q − θ) = 0).
  Vec2 equilibrium_link(const Vec2& theta) const noexcept;

  /// Total mechanical energy: link and rotor kinetic, spring and gravity potential (J).
  double energy(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d) const noexcept;

 private:
  ElasticArmParams p_;
  Mat2 k_ = Mat2::Zero();
  Mat2 k_inv_ = Mat2::Zero();
  Mat2 j_ = Mat2::Zero();
  Mat2 j_inv_ = Mat2::Zero();
  double gamma1_ = 0.0;  ///< (m1 d1 + (mr2 + m2) L1) g
  double gamma2_ = 0.0;  ///< m2 d2 g
};

}  // namespace motion::control
