#pragma once

#include <random>
#include <vector>

#include "control/models/chain_model.hpp"

namespace motion::bench {

/// The 6-DoF arm every benchmark runs on (config/robots/ur5.urdf).
const control::ChainModel& six_axis_model();

/// A pool of random states, cycled through so no call sees constants.
struct StatePool {
  explicit StatePool(Eigen::Index n, std::size_t size = 64, unsigned seed = 7);
  std::vector<control::JointVector> q, qd, qdd;
};

}  // namespace motion::bench
