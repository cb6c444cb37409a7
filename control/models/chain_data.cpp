#include "control/models/chain_data.hpp"

namespace motion::control {

ChainData::ChainData(const ChainModel& model) noexcept {
  const Eigen::Index n = model.dof();
  mass.setZero(n, n);
  bias.setZero(n);
  zero.setZero(n);
}

}  // namespace motion::control
