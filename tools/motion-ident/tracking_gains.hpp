#pragma once

#include <array>

#include "control/identification/fourier_excitation.hpp"
#include "control/laws/pid.hpp"
#include "control/models/chain_model.hpp"

namespace motion::ident_tool {

/// What the arm may carry beyond its model: identification runs on a machine whose payload is
/// not known yet, so the law is sized for the largest one it is rated for.
struct PayloadBound {
  double mass_kg = 5.0;    ///< the rated payload (a UR5's: 5 kg)
  double radius_m = 0.05;  ///< as a solid sphere of this radius
  double offset_m = 0.1;   ///< its centre this far from the last link's frame, along the last joint's axis (the tool's)
};

/// `model` with the payload merged into its last link (mass, centre of mass, inertia about it).
control::ChainModel with_payload(const control::ChainModel& model, const PayloadBound& payload);

/// The range of the inertia each joint drives along a run: the smallest and the largest diagonal
/// entry of the mass matrix of `model` carrying `payload`, over the states of one period of
/// `excitation` and of the straight path from `rest` to its start.
struct InertiaRange {
  control::JointVector low;
  control::JointVector high;
};
InertiaRange inertia_range(const control::ChainModel& model, const ident::FourierExcitation& excitation,
                           const control::JointVector& rest, const PayloadBound& payload);

/// A bound of the torque the law's model leaves out, per joint, along the same run: the largest
/// gravity torque of the payload bound (|g of model+payload − g of model|) plus a friction bound
/// of `friction_fraction` of the joint's rated torque (its effort limit).
control::JointVector unmodelled_torque_bound(const control::ChainModel& model, const ident::FourierExcitation& excitation,
                                             const control::JointVector& rest, const PayloadBound& payload,
                                             double friction_fraction);

/// Independent-joint PID gains in torque units with a triple pole at −ωn on the inertia J of
/// each joint: J s³ + Kd s² + Kp s + Ki = J (s + ωn)³, so Kp = 3 J ωn², Kd = 3 J ωn,
/// Ki = J ωn³. The integral takes what the model leaves out and does not vary (gravity of an
/// unmodelled payload, a drive's bias); a step d of unmodelled torque (friction changing sign)
/// gives at most e = 2 e⁻² d / (J ωn²) ≈ 0.27 d / (J ωn²), the peak of d t² e^{−ωn t}/(2 J).
/// The loop is stable for any true inertia M < 9 J (Routh: 9 J² ωn³ > M J ωn³), and its fastest
/// pole, about 3 ωn J/M, is fastest where M is smallest: so J is the smallest inertia of the run
/// (InertiaRange::low), the model's links with the payload bound, which the heavier truth only
/// exceeds, and ωn is what the cycle's delays allow at that J.
std::array<control::PidAxisGains, control::kMaxJoints> triple_pole_gains(const control::JointVector& inertia_kgm2,
                                                                         double natural_frequency_rad_s);

/// How much faster than its designed 3 ωn the gains' derivative loop can run along the run,
/// counting the coupling the per-joint rule ignores: s = max over the run's states of the largest
/// λ of diag(J) v = λ M(q) v, for the lightest arm the run may meet (`model` as it is, without a
/// payload; the truth only adds mass). With Kd = 3 ωn diag(J), the fastest mode of M⁻¹Kd is 3 ωn s.
double derivative_speed_ratio(const control::ChainModel& model, const ident::FourierExcitation& excitation,
                              const control::JointVector& rest, const control::JointVector& inertia_kgm2);

/// The largest ωn that keeps the fastest derivative mode's phase lost to the loop's delay within
/// `phase_rad`: 3 ωn s τ ≤ φ, so ωn ≤ φ / (3 s τ). τ is the feedback's whole delay: the bus's
/// cycles, half a cycle of the torque's hold, and the velocity filter's group delay.
double delay_limited_natural_frequency(double speed_ratio, double delay_s, double phase_rad) noexcept;

/// The peak following error the rule above predicts for a step of `torque_step_nm` on a joint
/// of inertia J: 2 e⁻² d / (J ωn²).
double step_error_peak_rad(double torque_step_nm, double inertia_kgm2, double natural_frequency_rad_s) noexcept;

}  // namespace motion::ident_tool
