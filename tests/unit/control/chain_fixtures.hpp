#pragma once

#include <random>

#include "control/models/two_link_chain.hpp"

namespace motion::control::test {

using control::two_link_chain;

/// A random vector with entries uniform in [−scale, scale].
JointVector random_vector(std::mt19937_64& rng, Eigen::Index n, double scale);

}  // namespace motion::control::test
