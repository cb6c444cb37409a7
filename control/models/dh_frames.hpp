#pragma once

#include <array>

#include "control/models/spatial.hpp"
#include "control/types.hpp"

namespace motion::control {

class ChainModel;

/// One joint and its link in modified Denavit–Hartenberg frames: frame i' sits at origin_m in
/// frame (i−1)', turned by Rx(α) · Rz(θ), where θ = θ₀ + q for a revolute joint and the origin
/// moves by q along slide_axis for a prismatic one. Frame i' has its z on joint i's axis and its x on the common
/// normal towards the next axis, so every joint turns or slides along its own z and each
/// parent-to-child rotation is two plane rotations rather than a full 3×3 product.
struct DhJoint {
  bool revolute = true;
  double cos_alpha = 1.0, sin_alpha = 0.0;    ///< α: the twist about the parent's x
  double cos_2alpha = 1.0, sin_2alpha = 0.0;  ///< for turning inertias about x
  double theta0_rad = 0.0;                    ///< θ₀: the turn about z at q = 0
  double cos_theta0 = 1.0, sin_theta0 = 0.0;  ///< of θ₀ (a prismatic joint's constant turn)
  Vec3 origin_m = Vec3::Zero();               ///< origin of frame i' in frame (i−1)' at q = 0
  Vec3 slide_axis = Vec3::UnitZ();            ///< the joint axis in frame (i−1)': Rx(α) ż
  double mass_kg = 0.0;
  Vec3 first_moment = Vec3::Zero();  ///< m c in frame i'
  Sym3 inertia;                      ///< about the origin of frame i', its axes
  double armature_kgm2 = 0.0;
};

/// A ChainModel in the frames above, built with it: the form the dynamics kernels run on.
/// Frame (−1)' (the base's) is frame 0' at q = 0, so joint 0 carries no twist or offset.
struct DhChain {
  int dof = 0;
  std::array<DhJoint, kMaxJoints> joint{};
  Vec3 gravity_m_s2 = Vec3::Zero();  ///< in the base's primed frame
  Mat3 base_rotation = Mat3::Identity();  ///< the base's primed frame in the base frame
  Vec3 base_origin_m = Vec3::Zero();
  /// Frame i' in link i's frame (the URDF link frame): rotation and origin.
  std::array<Mat3, kMaxJoints> frame_rotation{};
  std::array<Vec3, kMaxJoints> frame_origin_m{};
};

/// Builds the DH form of a validated model (set-up code, called by ChainModel's constructor).
/// Throws ModelError if the frames cannot represent the chain exactly (they always can: the
/// check guards the construction itself).
DhChain make_dh_chain(const ChainModel& model);

}  // namespace motion::control
