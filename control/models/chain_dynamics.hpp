#pragma once

#include "control/models/chain_data.hpp"
#include "control/models/dynamics_model.hpp"
#include "control/models/forward_dynamics.hpp"

namespace motion::control {

/// A ChainModel behind the DynamicsModel interface, so plants and laws use any chain.
/// Holds a copy of the (constant) model and its own Data; one instance per thread.
class ChainDynamics final : public DynamicsModel {
 public:
  explicit ChainDynamics(const ChainModel& model);

  Eigen::Index dof() const noexcept override { return model_.dof(); }
  void mass_matrix(const JointVector& q, JointMatrix& m) noexcept override;
  void coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept override;
  void gravity(const JointVector& q, JointVector& g) noexcept override;
  void inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                        JointVector& tau) noexcept override;
  double energy(const JointVector& q, const JointVector& qd) noexcept override;

  /// q̈ for torque τ. RT-safe.
  void forward_dynamics(const JointVector& q, const JointVector& qd, const JointVector& tau, JointVector& qdd) noexcept;

  const ChainModel& model() const noexcept { return model_; }
  ChainData& data() noexcept { return data_; }

 private:
  ChainModel model_;
  ChainData data_;
  ForwardDynamics fd_;
};

}  // namespace motion::control
