#pragma once

#include <string>

#include "control/models/chain_model.hpp"

namespace motion::control {

/// Loads a serial chain from a URDF file (Debian liburdfdom). Revolute, continuous and
/// prismatic joints become chain joints; fixed joints are folded into the transforms, and the
/// mass of links they carry is lumped into the moving link (the base's own mass is ignored:
/// the base is fixed). A joint's <dynamics friction damping> becomes its Coulomb and viscous
/// friction, its <limit lower upper> its position range. Gravity is URDF's implicit −9.81 m/s² along z unless given.
/// Throws ModelError naming the file and the link or joint: unparsable file, branching chain,
/// floating/planar joints, non-positive mass, inertia not positive definite, zero axis.
ChainModel load_urdf(const std::string& path, const Vec3& gravity_m_s2 = Vec3(0.0, 0.0, -9.81));

/// As load_urdf() from a string; `source` names it in error messages.
ChainModel load_urdf_string(const std::string& xml, const std::string& source,
                            const Vec3& gravity_m_s2 = Vec3(0.0, 0.0, -9.81));

}  // namespace motion::control
