#pragma once

#include <array>

#include "control/models/chain_model.hpp"

namespace motion::control {

/// The mutable workspace of the chain algorithms, preallocated at fixed capacity (kMaxJoints).
/// One Data per thread per model; the algorithms never allocate.
struct ChainData {
  explicit ChainData(const ChainModel& model) noexcept;

  // Joint transforms for the last q: frame i in its parent's frame, and in the base frame.
  std::array<Mat3, kMaxJoints> parent_r{};
  std::array<Vec3, kMaxJoints> parent_p{};
  std::array<Mat3, kMaxJoints> world_r{};
  std::array<Vec3, kMaxJoints> world_p{};

  // The same joint transforms in DH frames (model.dh()), as RNEA, CRBA and forward dynamics use
  // them: cos θ, sin θ, and the origin of frame i' in frame (i−1)'.
  std::array<double, kMaxJoints> cos_theta{};
  std::array<double, kMaxJoints> sin_theta{};
  std::array<Vec3, kMaxJoints> origin_m{};

  // gravity_torque's recursion, link frames: the force on each link from its parent and the
  // moment about its origin.
  std::array<Vec3, kMaxJoints> force{};
  std::array<Vec3, kMaxJoints> moment{};

  // Coriolis matrix, spatial quantities in base axes at the base origin.
  std::array<Vec6, kMaxJoints> s{};      ///< joint motion subspace
  std::array<Vec6, kMaxJoints> s_dot{};  ///< its time derivative
  std::array<Vec6, kMaxJoints> v{};      ///< body spatial velocity
  std::array<Mat6, kMaxJoints> body_i{};
  Mat6 comp_inertia = Mat6::Zero();
  Mat6 comp_b = Mat6::Zero();
};

}  // namespace motion::control
