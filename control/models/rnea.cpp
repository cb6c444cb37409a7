#include "control/models/rnea.hpp"

#include "control/models/dof_dispatch.hpp"
#include "control/models/rnea_kernel.hpp"

namespace motion::control {

void rnea(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
          const JointVector& qdd, JointVector& tau) noexcept {
  rnea(model, data, q, qd, qdd, true, tau);
}

void rnea(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
          const JointVector& qdd, bool with_gravity, JointVector& tau) noexcept {
  tau.resize(model.dof());
  with_fixed_dof(model.dof(), [&](auto dof) {
    constexpr int n = decltype(dof)::value;
    dh_joint_transforms<n>(model.dh(), q, data);
    dh_rnea<n, true>(model.dh(), data, qd, qdd, with_gravity, tau);
  });
}

}  // namespace motion::control
