#pragma once

#include <vector>

#include "control/models/dynamics_model.hpp"

namespace motion::control {

/// Axes that do not act on each other: each is a motor with its load, an inertia J_i at the
/// shaft (a rotary table, a belt axis, each joint of a gantry behind its own drive):
///   M = diag(J), C = 0, g = 0, E = ½ Σ J_i q̇_i².
/// Friction stays with the friction model. Throws std::invalid_argument for no axes, more than
/// kMaxJoints, or an inertia that is not finite and positive.
class IndependentAxes final : public DynamicsModel {
 public:
  explicit IndependentAxes(const std::vector<double>& inertia_kgm2);

  Eigen::Index dof() const noexcept override { return n_; }
  void mass_matrix(const JointVector& q, JointMatrix& m) noexcept override;
  void coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept override;
  void gravity(const JointVector& q, JointVector& g) noexcept override;
  void inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                        JointVector& tau) noexcept override;
  double energy(const JointVector& q, const JointVector& qd) noexcept override;

 private:
  Eigen::Index n_;
  JointVector inertia_;
};

}  // namespace motion::control
