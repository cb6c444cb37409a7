#pragma once

#include "control/models/chain_data.hpp"

namespace motion::control {

/// Recursive Newton–Euler inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + g(q), armature included.
/// Gravity enters as a base acceleration −g. Link-frame recursion, O(n). RT-safe.
void rnea(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
          const JointVector& qdd, JointVector& tau) noexcept;

/// As rnea() but with gravity switched on or off, for the bias term C q̇ (+ g). RT-safe.
void rnea(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
          const JointVector& qdd, bool with_gravity, JointVector& tau) noexcept;

}  // namespace motion::control
