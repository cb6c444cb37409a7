#pragma once

#include "control/models/dynamics_model.hpp"

namespace motion::control {

/// Parameters of the planar 2-link arm of the flexible-joint study (§2.3), links as uniform
/// thin rods, q1 measured from the horizontal, q2 relative to link 1, gravity along −y.
/// The rigid version adds the rotor inertias to the diagonal: with θ = q the reduced elastic
/// model B(q) q̈ + c + G = K(θ − q), J θ̈ + K(θ − q) = τ becomes (B + J) q̈ + c + G = τ.
struct TwoLinkParams {
  double l1 = 0.5;        ///< link 1 length (m)
  double m1 = 10.0;       ///< link 1 mass (kg)
  double m2 = 0.5;        ///< link 2 mass (kg)
  double d1 = 0.25;       ///< joint 1 → centre of mass 1 (m)
  double d2 = 0.25;       ///< joint 2 → centre of mass 2 (m)
  double i1 = 10.0 * 0.25 / 12.0;  ///< link 1 inertia about its centre, m1 L1²/12 (kg m²)
  double i2 = 0.5 * 0.25 / 12.0;   ///< link 2 inertia about its centre, m2 L2²/12 (kg m²)
  double mr2 = 2.0;       ///< rotor of motor 2, a point mass at the end of link 1 (kg)
  double jm1 = 10.0 * 0.25 / 12.0 + 10.0 * 0.0625 + 2.0 * 0.25;  ///< rotor inertia 1 (kg m²)
  double jm2 = 0.5 * 0.25 / 12.0 + 0.5 * 0.0625;                 ///< rotor inertia 2 (kg m²)
  double gravity = 9.81;  ///< (m/s²)

  /// The study's lumped constants, eq. (21).
  double a1() const noexcept { return i1 + m1 * d1 * d1 + (mr2 + m2) * l1 * l1 + i2 + m2 * d2 * d2; }
  double a2() const noexcept { return i2 + m2 * d2 * d2; }
  double a3() const noexcept { return m2 * l1 * d2; }
};

/// Closed-form dynamics of the rigid 2-link arm, from the Lagrangian:
///   M = [a1 + 2 a3 c2 + Jm1, a2 + a3 c2; a2 + a3 c2, a2 + Jm2],
///   C = a3 s2 [−q̇2, −(q̇1 + q̇2); q̇1, 0],
///   g = [(m1 d1 + (mr2 + m2) L1) g c1 + m2 d2 g c12; m2 d2 g c12].
/// (The study prints M11 = a1 + a3 c2 and a Coriolis term without the factor 2; the Lagrangian
/// gives 2 a3 c2 and 2 q̇1 q̇2, and only that version conserves energy.)
class TwoLinkArm final : public DynamicsModel {
 public:
  explicit TwoLinkArm(const TwoLinkParams& params = {}, bool include_rotors = true) noexcept;

  Eigen::Index dof() const noexcept override { return 2; }
  void mass_matrix(const JointVector& q, JointMatrix& m) noexcept override;
  void coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept override;
  void gravity(const JointVector& q, JointVector& g) noexcept override;
  void inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                        JointVector& tau) noexcept override;
  double energy(const JointVector& q, const JointVector& qd) noexcept override;

  const TwoLinkParams& params() const noexcept { return p_; }
  /// Link-side inertia B(q) alone, without rotors (for the elastic model).
  void link_inertia(const JointVector& q, JointMatrix& b) const noexcept;

 private:
  TwoLinkParams p_;
  double jm1_;
  double jm2_;
};

}  // namespace motion::control
