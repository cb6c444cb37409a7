#include "control/plants/chain_plant.hpp"

namespace motion::control {

ChainPlant::ChainPlant(const ChainModel& model, const JointFriction& friction) : dyn_(model), friction_(friction) {
  const Eigen::Index n = dyn_.dof();
  for (JointVector* v : {&q_, &qd_, &k1v_, &k2v_, &k3v_, &k4v_, &k2q_, &k3q_, &k4q_, &qs_, &vs_, &fric_, &net_}) {
    v->setZero(n);
  }
}

void ChainPlant::reset(const JointVector& q, const JointVector& qd) noexcept {
  q_ = q;
  qd_ = qd;
}

void ChainPlant::acceleration(const JointVector& q, const JointVector& qd, const JointVector& tau,
                              JointVector& qdd) noexcept {
  friction_.torque(qd, fric_);
  net_ = tau - fric_;
  dyn_.forward_dynamics(q, qd, net_, qdd);
}

void ChainPlant::step(double dt, const JointVector& tau) noexcept {
  acceleration(q_, qd_, tau, k1v_);
  qs_ = q_ + 0.5 * dt * qd_;
  k2q_ = qd_ + 0.5 * dt * k1v_;
  acceleration(qs_, k2q_, tau, k2v_);
  qs_ = q_ + 0.5 * dt * k2q_;
  k3q_ = qd_ + 0.5 * dt * k2v_;
  acceleration(qs_, k3q_, tau, k3v_);
  qs_ = q_ + dt * k3q_;
  k4q_ = qd_ + dt * k3v_;
  acceleration(qs_, k4q_, tau, k4v_);
  q_ += (dt / 6.0) * (qd_ + 2.0 * k2q_ + 2.0 * k3q_ + k4q_);
  qd_ += (dt / 6.0) * (k1v_ + 2.0 * k2v_ + 2.0 * k3v_ + k4v_);
}

}  // namespace motion::control
