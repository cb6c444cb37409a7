#pragma once

#include <string>

#include "control/models/chain_model.hpp"

namespace motion::control {

/// The chain as a URDF robot that load_urdf() reads back to the same chain: a massless base
/// link, then each joint (origin xyz/rpy in its parent link's frame, axis, <limit>,
/// <dynamics damping friction> from its viscous and Coulomb friction) and the link it moves
/// (<inertial> at the centre of mass, inertia about it in the link's axes). `comment` opens the
/// file (what it is, where it came from); it must not contain "--". URDF has no armature and no
/// Stribeck term: a joint's non-zero armature or breakaway torque is named in the comment.
std::string urdf_text(const ChainModel& model, const std::string& comment);

/// Writes urdf_text() to `path`. Throws ModelError if the file cannot be written.
void write_urdf(const std::string& path, const ChainModel& model, const std::string& comment);

}  // namespace motion::control
