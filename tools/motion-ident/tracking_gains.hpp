#pragma once

#include "control/identification/fourier_excitation.hpp"
#include "control/models/chain_model.hpp"

namespace motion::ident_tool {

/// What the arm may carry beyond its model: identification runs on a machine whose payload is
/// not known yet, so the law is sized for the largest one it is rated for.
struct PayloadBound {
  double mass_kg = 5.0;    ///< the rated payload (a UR5's: 5 kg)
  double radius_m = 0.05;  ///< as a solid sphere of this radius
  double offset_m = 0.1;   ///< its centre this far from the last link's frame, along the last joint's axis (the tool's)
  /// The least the arm carries (the same body, lighter): the lightest arm the run may meet, which
  /// bounds how fast the derivative loop gets. 0 when the arm may run bare.
  double min_mass_kg = 0.0;
};

/// `bound` at its least mass: the lightest payload the run may meet.
PayloadBound lightest(const PayloadBound& bound);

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

/// How much faster than designed a law that acts through `law_model`'s inertia (computed torque)
/// can run on the lightest arm the run may meet: the largest λ of M̂(q) v = λ M(q) v over the
/// run's states, M̂ of `law_model`, M of `lightest`. Both must be the same kinematic chain.
double inertia_ratio_bound(const control::ChainModel& law_model, const control::ChainModel& lightest,
                           const ident::FourierExcitation& excitation, const control::JointVector& rest);

/// The largest ωn that keeps the fastest mode's phase lost to the loop's delay within
/// `phase_rad`: computed torque with the integral and ζ = 1 has its fastest pole near 3 s ωn for
/// an inertia ratio s (inertia_ratio_bound), so 3 ωn s τ ≤ φ, and ωn ≤ φ / (3 s τ). τ is the
/// feedback's whole delay: the bus's cycles, half a cycle of the torque's hold, and the velocity
/// filter's group delay.
double delay_limited_natural_frequency(double speed_ratio, double delay_s, double phase_rad) noexcept;

/// The peak following error of the triple pole at −ωn for a step of `torque_step_nm` on a joint
/// of inertia J: 2 e⁻² d / (J ωn²), the peak of d t² e^{−ωn t} / (2 J).
double step_error_peak_rad(double torque_step_nm, double inertia_kgm2, double natural_frequency_rad_s) noexcept;

}  // namespace motion::ident_tool
