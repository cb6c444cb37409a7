#pragma once

#include "control/models/chain_data.hpp"

namespace motion::control {

/// Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)): CRBA for M and RNEA at q̈ = 0 for the
/// bias on one set of joint transforms, then a fixed-size Cholesky solve on the stack. RT-safe.
class ForwardDynamics {
 public:
  explicit ForwardDynamics(const ChainModel& model) noexcept { (void)model; }
  void compute(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
               const JointVector& tau, JointVector& qdd) noexcept;
};

}  // namespace motion::control
