#pragma once

#include <random>
#include <string>
#include <vector>

#include "control/models/chain_model.hpp"

namespace motion::bench {

/// The URDF of the 6-DoF arm every benchmark runs on (config/robots/ur5.urdf).
const std::string& six_axis_urdf();

/// That arm as motiond loads it.
const control::ChainModel& six_axis_model();

/// A pool of random states, cycled through so no call sees constants.
struct StatePool {
  explicit StatePool(Eigen::Index n, std::size_t size = 64, unsigned seed = 7);
  std::vector<control::JointVector> q, qd, qdd;
};

}  // namespace motion::bench
