#pragma once

#include <Eigen/Cholesky>

#include "control/models/chain_data.hpp"

namespace motion::control {

/// Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)): CRBA for M, RNEA at q̈ = 0 for the
/// bias, a Cholesky solve at fixed capacity. Owns its factorisation workspace. RT-safe.
class ForwardDynamics {
 public:
  explicit ForwardDynamics(const ChainModel& model) noexcept;
  void compute(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
               const JointVector& tau, JointVector& qdd) noexcept;

 private:
  Eigen::LLT<JointMatrix> llt_;
  JointVector rhs_;
};

}  // namespace motion::control
