#include "control/models/chain_dynamics.hpp"

#include "control/models/coriolis.hpp"
#include "control/models/crba.hpp"
#include "control/models/gravity.hpp"
#include "control/models/rnea.hpp"

namespace motion::control {

ChainDynamics::ChainDynamics(const ChainModel& model) : model_(model), data_(model_), fd_(model_) {
  m_work_.setZero(model_.dof(), model_.dof());
  c_work_.setZero(model_.dof(), model_.dof());
  g_work_.setZero(model_.dof());
}

void ChainDynamics::mass_matrix(const JointVector& q, JointMatrix& m) noexcept { crba(model_, data_, q, m); }

void ChainDynamics::coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept {
  control::coriolis_matrix(model_, data_, q, qd, c);
}

void ChainDynamics::gravity(const JointVector& q, JointVector& g) noexcept { gravity_torque(model_, data_, q, g); }

void ChainDynamics::inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                     JointVector& tau) noexcept {
  rnea(model_, data_, q, qd, qdd, tau);
}

double ChainDynamics::energy(const JointVector& q, const JointVector& qd) noexcept {
  crba(model_, data_, q, m_work_);
  return 0.5 * qd.dot(m_work_ * qd) + potential_energy(model_, data_, q);
}

void ChainDynamics::forward_dynamics(const JointVector& q, const JointVector& qd, const JointVector& tau,
                                     JointVector& qdd) noexcept {
  fd_.compute(model_, data_, q, qd, tau, qdd);
}

}  // namespace motion::control
