#pragma once

#include "control/models/chain_dynamics.hpp"
#include "control/models/friction.hpp"
#include "control/plants/plant.hpp"

namespace motion::control {

/// A simulated rigid chain of any shape (from URDF or YAML) that owns its model, for the
/// simulated bus: RK4 on q̈ = FD(q, q̇, τ − τf) with the chain's forward dynamics (CRBA, the RNEA
/// bias and a Cholesky solve), which skips forming C(q, q̇). Allocation-free and RT-safe after
/// construction.
class ChainPlant final : public Plant {
 public:
  ChainPlant(const ChainModel& model, const JointFriction& friction);

  Eigen::Index dof() const noexcept override { return dyn_.dof(); }
  void reset(const JointVector& q, const JointVector& qd) noexcept override;
  void step(double dt_s, const JointVector& tau_nm) noexcept override;
  const JointVector& position() const noexcept override { return q_; }
  const JointVector& velocity() const noexcept override { return qd_; }
  double energy() noexcept override { return dyn_.energy(q_, qd_); }

  const ChainModel& model() const noexcept { return dyn_.model(); }

 private:
  void acceleration(const JointVector& q, const JointVector& qd, const JointVector& tau, JointVector& qdd) noexcept;

  ChainDynamics dyn_;
  JointFriction friction_;
  JointVector q_, qd_, k1v_, k2v_, k3v_, k4v_, k2q_, k3q_, k4q_, qs_, vs_, fric_, net_;
};

}  // namespace motion::control
