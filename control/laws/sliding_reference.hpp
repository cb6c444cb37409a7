#pragma once

#include "control/laws/controller.hpp"

namespace motion::control {

/// Sliding-variable gains of one axis: r = ė + Λ e, and the damping K on r.
struct PassivityAxisGains {
  double lambda_rad_s = 10.0;  ///< Λ > 0: the error decays as e^{−Λt} once r = 0
  double k_nm_s = 50.0;        ///< K > 0 (N m s / rad)
};

/// The Slotine–Li reference the passivity-based laws (robust and adaptive computed torque)
/// start from, axis by axis over the first n:
///   e = q_d − q,  r = ė + Λe,  q̇_r = q̇_d + Λe,  q̈_r = q̈_d + Λė.
/// r, qd_r and qdd_r must hold n entries. RT-safe.
inline void sliding_reference(const PassivityAxisGains* axis, Eigen::Index n, const JointReference& ref,
                              const JointState& state, JointVector& r, JointVector& qd_r, JointVector& qdd_r) noexcept {
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lambda = axis[i].lambda_rad_s;
    const double e = ref.position[i] - state.position[i];
    const double ed = ref.velocity[i] - state.velocity[i];
    r[i] = ed + lambda * e;
    qd_r[i] = ref.velocity[i] + lambda * e;
    qdd_r[i] = ref.acceleration[i] + lambda * ed;
  }
}

}  // namespace motion::control
