#pragma once

#include "control/models/chain_data.hpp"

namespace motion::control {

/// Gravity torque g(q): the static part of RNEA without the velocity terms. RT-safe.
void gravity_torque(const ChainModel& model, ChainData& data, const JointVector& q, JointVector& g) noexcept;

/// Potential energy −Σ m_i gᵀ c_i (base frame). RT-safe.
double potential_energy(const ChainModel& model, ChainData& data, const JointVector& q) noexcept;

}  // namespace motion::control
