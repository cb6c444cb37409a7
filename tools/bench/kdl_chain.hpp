#pragma once

#include <string>

#include <kdl/chain.hpp>
#include <kdl/tree.hpp>

#include "control/models/chain_model.hpp"

namespace motion::bench {

/// The KDL tree of a URDF file, built by kdl_parser's rules: one segment per joint, named for
/// its child link, whose frame is the joint's origin in the parent link's frame, whose joint
/// axis is that origin's rotation applied to the URDF axis (a fixed joint gets KDL's fixed
/// joint), and whose inertia is the child link's (its inertia tensor turned from the inertial
/// frame into the link's axes). The root link's own inertia is dropped, as kdl_parser drops it.
/// Throws std::runtime_error on a file that cannot be read or an unsupported joint type.
KDL::Tree kdl_tree_from_urdf(const std::string& path);

/// The serial chain from the URDF's root link to `tip_link` in that tree (what kdl_parser's
/// user gets from Tree::getChain). Throws std::runtime_error if there is no such link.
KDL::Chain kdl_chain_from_urdf(const std::string& path, const std::string& tip_link);

/// The same construction from a ChainModel (for chains that do not come from a URDF): one
/// segment per joint, the joint origin as its frame, the link inertia, the armature as the
/// KDL joint's rotor inertia.
KDL::Chain to_kdl(const control::ChainModel& model);

}  // namespace motion::bench
