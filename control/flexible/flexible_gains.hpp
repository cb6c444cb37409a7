#pragma once

#include <array>

#include "control/flexible/elastic_arm.hpp"

namespace motion::control {

/// Gain rules for the elastic-joint laws. Every gain follows from the joint's linearised model,
/// decoupled at a nominal configuration, by one rule per law, applied the same way at every
/// stiffness. Set-up code: may allocate, throws nothing.
///
/// Nominal joint i: link inertia b_i = B_ii(q2 = ±π/2) (the middle of the inertia range the
/// move q2: 0 → −π sweeps), rotor inertia j_i, stiffness k_i.
///
/// Design bandwidth (every law that can place its poles):
///   ω_i = min( sqrt(k_i (1/b_i + 1/j_i)), 0.2 / T )
/// i.e. the joint's own free elastic frequency (the closed loop is asked to be as fast as the
/// elastic mode, never faster: the torque for a given error grows with (ω/ω_e)⁴), capped so that
/// ω T ≤ 0.2 for a controller with period T (the zero-order hold's lag ωT/2 stays below 6°).
struct JointNominal {
  double b = 0.0;      ///< link inertia (kg m²)
  double j = 0.0;      ///< rotor inertia (kg m²)
  double k = 0.0;      ///< stiffness (N m / rad)
  double omega = 0.0;  ///< design bandwidth ω (rad/s)
};

std::array<JointNominal, 2> nominal_joints(const ElasticArm& arm, double control_period_s) noexcept;

/// Rigid computed torque on the rigid model (B + J): ë + Kd ė + Kp e = 0 with a double pole at −ω.
struct RigidCtcGains {
  Vec2 kp = Vec2::Zero();
  Vec2 kd = Vec2::Zero();
};
RigidCtcGains rigid_ctc_gains(const ElasticArm& arm, double control_period_s) noexcept;

/// Motor-side PD of Sgc and Egc: τ = Kp(θ* − θ) − Kd θ̇ + gravity terms. The link is not fed
/// back, so the four poles of (j s² + Kd s + Kp + k)(b s² + k) − k² cannot be placed at will,
/// and a regulator's −Kd θ̇ makes the link lag a moving reference by about (Kd/Kp) q̇_d. The rule
/// is the LQ/H2 one: the (Kp, Kd) > 0 that minimise the H2 norm from a reference velocity to
/// the link error of the linearised joint sampled at the control period with a zero-order hold,
/// the reference velocity modelled as white noise through a first-order filter at the move's
/// bandwidth ω_r = 2π/T_move. That weighs the lag against the ringing of the elastic mode that a
/// stiff motor loop leaves undamped, and the sampling keeps the gains within what a discrete
/// loop can hold. Found by a refined log-grid search; the H2 norm from a discrete Lyapunov
/// equation on the exactly discretised (Van Loan) model.
struct MotorPdGains {
  Vec2 kp = Vec2::Zero();
  Vec2 kd = Vec2::Zero();
  Vec2 h2 = Vec2::Zero();          ///< the achieved H2 norm
  Vec2 decay_rate = Vec2::Zero();  ///< min(−Re p) of the loop at those gains (1/s), for the report
};
/// That H2 norm (the RMS of e = q − q_d at the samples); +∞ when the sampled loop is unstable.
double motor_pd_h2(const JointNominal& joint, double kp, double kd, double reference_bandwidth_rad_s,
                   double control_period_s);
/// min(−Re p) of the same loop.
double motor_pd_decay_rate(const JointNominal& joint, double kp, double kd);
MotorPdGains motor_pd_gains(const ElasticArm& arm, double control_period_s, double move_duration_s);

/// Spm: slow part rigid CTC v = q̈d + Kd ė + Kp e on (B + J); fast part a PD on the elastic
/// torque towards its slow-manifold value, τ_f = Kpτ(z̄ − τ_el) − Dτ τ̇_el. The linearised loop
/// (j b/k) s⁴ + Dτ b s³ + (s_ + Kpτ b)(s² + Kd s + Kp) with s_ = b + j is placed at (s + ω)⁴:
/// Dτ = 4ωj/k, Kpτ = (6ω² j b/k − s_)/b, Kd = 2ω/3, Kp = ω²/6.
struct SpmGains {
  Vec2 kp = Vec2::Zero();
  Vec2 kd = Vec2::Zero();
  Vec2 kp_tau = Vec2::Zero();
  Vec2 kd_tau = Vec2::Zero();  ///< N m/(N m/s) = s
};
SpmGains spm_gains(const ElasticArm& arm, double control_period_s) noexcept;

/// Pba: link-side correction inside θ_ref (Kd, Kp), motor-side inertia shaping Jθ with stiffness
/// Kθ and damping Dθ. Linearised: (s² + Kd s + Kp + k/b)(s² + Dθ/Jθ s + (Kθ + k)/Jθ) − k²/(b Jθ),
/// placed at (s + ω)⁴ by the factor pair (s² + 3ωs + 2.5ω²)(s² + ωs + 0.5ω²) − ω⁴/4:
/// Kd = 3ω, Kp = 2.5ω² − k/b, Jθ = 4k²/(b ω⁴), Dθ = ω Jθ, Kθ = 0.5ω² Jθ − k.
struct PbaGains {
  Vec2 kp = Vec2::Zero();
  Vec2 kd = Vec2::Zero();
  Vec2 j_theta = Vec2::Zero();
  Vec2 k_theta = Vec2::Zero();
  Vec2 d_theta = Vec2::Zero();
};
PbaGains pba_gains(const ElasticArm& arm, double control_period_s) noexcept;

/// Bcd: backstepping on the link error chain e, ė, ë, e⁽³⁾ with virtual-control gains c = ω and
/// cross-term weights γ = ω² (V = Σ z_i²/(2 ω^{2(i−1)}), V̇ = −ω Σ z_i²/ω^{2(i−1)}): closed-loop
/// poles ω(−1 ± 1.618j), ω(−1 ± 0.618j), all with real part −ω.
struct BcdGains {
  Vec2 c = Vec2::Zero();
  Vec2 gamma = Vec2::Zero();
};
BcdGains bcd_gains(const ElasticArm& arm, double control_period_s) noexcept;

}  // namespace motion::control
