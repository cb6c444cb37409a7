#pragma once

#include "control/models/chain_data.hpp"

namespace motion::control {

/// The Coriolis/centrifugal matrix C(q, q̇) whose entries are Christoffel sums, so that
/// C q̇ is the velocity part of RNEA and Ṁ − 2C is skew-symmetric. Each body contributes
/// Jᵢᵀ (Iᵢ J̇ᵢ + Bᵢ Jᵢ) with the body Coriolis matrix Bᵢ = ½((vᵢ×*) Iᵢ + (Iᵢ vᵢ)×̄* − Iᵢ (vᵢ×));
/// summed over composites as C_jk = S_jᵀ (Σ_{i ≥ max(j,k)} Iᵢ Ṡ_k + Bᵢ S_k). O(n²). RT-safe.
void coriolis_matrix(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
                     JointMatrix& c) noexcept;

}  // namespace motion::control
