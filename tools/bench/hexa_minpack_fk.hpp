#pragma once

#include "control/kinematics/hexa_kinematics.hpp"

namespace motion::bench {

/// The hexa delta's FK by Eigen's MINPACK port (unsupported HybridNonLinearSolver: hybrj,
/// Powell's dogleg with Broyden updates of an analytic Jacobian), as a peer for
/// HexaKinematics::forward: the same six constraints |p + R cᵢ − elbowᵢ|² − L_f² = 0, in
/// x = (p, δ) with R = exp(δ) R_warm, from the warm start `pose`. On success `pose` holds the solution, judged as a caller would by its
/// residual: every |‖wᵢ‖² − L_f²| ≤ 2 L_f · 1e-12 m. Not RT-safe (allocates).
bool minpack_hexa_fk(const control::HexaKinematics& kin, const control::JointVector& q, control::TaskPose& pose);

}  // namespace motion::bench
