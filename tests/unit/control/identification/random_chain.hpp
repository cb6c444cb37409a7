#pragma once

#include <random>

#include "control/identification/parameter_layout.hpp"

namespace motion::ident::test {

/// A serial chain with random kinematics (origins, general and principal axes, some prismatic
/// joints), random physically consistent links and random friction with the layout's ε and vs.
control::ChainModel random_chain(std::mt19937_64& rng, Eigen::Index dof, const JointTerms& terms);

/// Entries uniform in [−scale, scale].
control::JointVector random_joint_vector(std::mt19937_64& rng, Eigen::Index n, double scale);

/// A random inertia about the centre of mass with principal moments that satisfy the triangle
/// inequality strictly, in a random orientation.
control::Mat3 random_inertia(std::mt19937_64& rng, double scale);

}  // namespace motion::ident::test
