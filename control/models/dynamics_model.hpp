#pragma once

#include <cstddef>

#include "control/types.hpp"

namespace motion::control {

/// Rigid-body dynamics of one joint group: M(q) q̈ + C(q, q̇) q̇ + g(q) = τ (friction apart).
/// An instance owns its workspace; use one instance per thread. Every method is allocation-free
/// and RT-safe once the instance exists.
class DynamicsModel {
 public:
  virtual ~DynamicsModel() = default;
  virtual Eigen::Index dof() const noexcept = 0;

  /// Joint-space inertia M(q), symmetric positive definite.
  virtual void mass_matrix(const JointVector& q, JointMatrix& m) noexcept = 0;
  /// Coriolis/centrifugal matrix with Ṁ − 2C skew-symmetric (Christoffel symbols of the first kind).
  virtual void coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept = 0;
  /// Gravity torque g(q).
  virtual void gravity(const JointVector& q, JointVector& g) noexcept = 0;
  /// τ = M q̈ + C q̇ + g. Models with a faster algorithm (RNEA) override it.
  virtual void inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                JointVector& tau) noexcept;
  /// Total mechanical energy (kinetic + potential), for conservation checks. Not on the RT path.
  virtual double energy(const JointVector& q, const JointVector& qd) noexcept = 0;

 protected:
  JointMatrix m_work_;
  JointMatrix c_work_;
  JointVector g_work_;
};

}  // namespace motion::control
