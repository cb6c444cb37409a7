#pragma once

#include <random>

#include "control/models/two_link_chain.hpp"

namespace motion::control::test {

using control::two_link_chain;

/// A random vector with entries uniform in [−scale, scale].
JointVector random_vector(std::mt19937_64& rng, Eigen::Index n, double scale);

/// A random serial chain of n joints (seeded by rng): revolute and prismatic joints; axes along
/// coordinate axes or anywhere; each joint's axis placed generally, parallel to, intersecting or
/// collinear with its parent's (the corner cases of a Denavit–Hartenberg frame); random masses,
/// centres of mass and positive-definite inertias; `armature` on each joint's diagonal when set;
/// gravity of 9.81 m/s² in a random direction.
ChainModel random_chain(std::mt19937_64& rng, int n, bool armature = false);

}  // namespace motion::control::test
