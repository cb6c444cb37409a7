#pragma once

#include "control/models/chain_model.hpp"
#include "control/models/two_link_arm.hpp"

namespace motion::control {

/// The foundation's rigid 2-link arm (TwoLinkArm) as a general chain with the same dynamics:
/// rods along x, joints about z, gravity along −y; the rotor of motor 2 (a point mass at the
/// end of link 1) lumped into link 1; the rotor inertias Jm1, Jm2 as joint armatures when
/// `include_rotors`. Only izz acts in the plane; ixx (rod axis) gets a small positive value so
/// the tensor is positive definite.
ChainModel two_link_chain(const TwoLinkParams& params = {}, bool include_rotors = true);

}  // namespace motion::control
