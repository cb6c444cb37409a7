#include "control/models/crba.hpp"

#include "control/models/crba_kernel.hpp"
#include "control/models/dof_dispatch.hpp"

namespace motion::control {

void crba(const ChainModel& model, ChainData& data, const JointVector& q, JointMatrix& m) noexcept {
  m.resize(model.dof(), model.dof());
  with_fixed_dof(model.dof(), [&](auto dof) {
    constexpr int n = decltype(dof)::value;
    dh_joint_transforms<n>(model.dh(), q, data);
    dh_crba<n>(model.dh(), data, m);
  });
}

}  // namespace motion::control
