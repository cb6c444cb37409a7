#pragma once

#include <cmath>

#include "control/types.hpp"

namespace motion::control {

/// Joint friction: Coulomb + viscous + Stribeck, with the sign smoothed near zero velocity
///   τf(v) = (Fc + (Fs − Fc) e^{−(v/vs)²}) tanh(v/ε) + Fv v.
/// The smoothing keeps both the simulated plant (RK4) and the feedforward free of chatter.
struct FrictionParams {
  double coulomb_nm = 0.0;             ///< Fc
  double static_nm = 0.0;              ///< Fs (breakaway); ≤ Fc disables the Stribeck bump
  double stribeck_velocity_rad_s = 0.1;  ///< vs
  double viscous_nm_s = 0.0;           ///< Fv (N m s / rad)
  double smoothing_rad_s = 0.01;       ///< ε of the smoothed sign

  /// Friction torque at velocity v (opposes motion when subtracted from the drive torque). RT-safe.
  double torque(double v) const noexcept {
    const double bump = static_nm > coulomb_nm ? (static_nm - coulomb_nm) *
                                                      std::exp(-(v / stribeck_velocity_rad_s) * (v / stribeck_velocity_rad_s))
                                                : 0.0;
    return (coulomb_nm + bump) * std::tanh(v / smoothing_rad_s) + viscous_nm_s * v;
  }
  /// Power the friction dissipates is τf(v)·v ≥ 0 for valid parameters.
  bool valid() const noexcept {
    return coulomb_nm >= 0.0 && static_nm >= 0.0 && viscous_nm_s >= 0.0 && stribeck_velocity_rad_s > 0.0 &&
           smoothing_rad_s > 0.0;
  }
};

/// Per-joint friction for a group. RT-safe.
struct JointFriction {
  FrictionParams joint[kMaxJoints];
  void torque(const JointVector& v, JointVector& out) const noexcept {
    out.resize(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = joint[i].torque(v[i]);
  }
};

}  // namespace motion::control
