#include "control/models/dynamics_model.hpp"

namespace motion::control {

void DynamicsModel::inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                     JointVector& tau) noexcept {
  mass_matrix(q, m_work_);
  coriolis_matrix(q, qd, c_work_);
  gravity(q, g_work_);
  tau.noalias() = m_work_ * qdd;
  tau.noalias() += c_work_ * qd;
  tau += g_work_;
}

}  // namespace motion::control
