#include "control/models/forward_dynamics.hpp"

#include "control/models/crba.hpp"
#include "control/models/rnea.hpp"

namespace motion::control {

ForwardDynamics::ForwardDynamics(const ChainModel& model) noexcept : llt_(model.dof()) {
  rhs_.setZero(model.dof());
}

void ForwardDynamics::compute(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
                              const JointVector& tau, JointVector& qdd) noexcept {
  crba(model, data, q, data.mass);
  rnea(model, data, q, qd, data.zero, true, data.bias);
  rhs_ = tau - data.bias;
  llt_.compute(data.mass);
  qdd = rhs_;
  llt_.solveInPlace(qdd);
}

}  // namespace motion::control
