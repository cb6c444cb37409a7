#pragma once

#include <random>

#include "control/models/chain_model.hpp"
#include "control/models/two_link_arm.hpp"

namespace motion::control::test {

/// The foundation's 2-link arm as a chain, built from the same parameters: rods along x,
/// joints about z, gravity along −y; the rotor of motor 2 a point mass lumped into link 1, the
/// rotor inertias as armatures (zero when `include_rotors` is false).
ChainModel two_link_chain(const TwoLinkParams& p, bool include_rotors);

/// A random vector with entries uniform in [−scale, scale].
JointVector random_vector(std::mt19937_64& rng, Eigen::Index n, double scale);

}  // namespace motion::control::test
