#include "control/plants/rigid_plant.hpp"

namespace motion::control {

RigidPlant::RigidPlant(DynamicsModel& model, const JointFriction& friction) noexcept
    : model_(model), friction_(friction), ldlt_(static_cast<Eigen::Index>(model.dof())) {
  const Eigen::Index n = model_.dof();
  for (JointVector* v : {&q_, &qd_, &k1q_, &k1v_, &k2q_, &k2v_, &k3q_, &k3v_, &k4q_, &k4v_, &qs_, &vs_, &bias_, &fric_}) {
    v->setZero(n);
  }
  m_.setZero(n, n);
  c_.setZero(n, n);
}

void RigidPlant::reset(const JointVector& q, const JointVector& qd) noexcept {
  q_ = q;
  qd_ = qd;
}

void RigidPlant::acceleration(const JointVector& q, const JointVector& qd, const JointVector& tau,
                              JointVector& qdd) noexcept {
  model_.mass_matrix(q, m_);
  model_.coriolis_matrix(q, qd, c_);
  model_.gravity(q, bias_);
  bias_.noalias() += c_ * qd;
  friction_.torque(qd, fric_);
  ldlt_.compute(m_);
  qdd = ldlt_.solve(tau - bias_ - fric_);
}

void RigidPlant::step(double dt, const JointVector& tau) noexcept {
  k1q_ = qd_;
  acceleration(q_, qd_, tau, k1v_);

  qs_ = q_ + 0.5 * dt * k1q_;
  vs_ = qd_ + 0.5 * dt * k1v_;
  k2q_ = vs_;
  acceleration(qs_, vs_, tau, k2v_);

  qs_ = q_ + 0.5 * dt * k2q_;
  vs_ = qd_ + 0.5 * dt * k2v_;
  k3q_ = vs_;
  acceleration(qs_, vs_, tau, k3v_);

  qs_ = q_ + dt * k3q_;
  vs_ = qd_ + dt * k3v_;
  k4q_ = vs_;
  acceleration(qs_, vs_, tau, k4v_);

  q_ += (dt / 6.0) * (k1q_ + 2.0 * k2q_ + 2.0 * k3q_ + k4q_);
  qd_ += (dt / 6.0) * (k1v_ + 2.0 * k2v_ + 2.0 * k3v_ + k4v_);
}

}  // namespace motion::control
