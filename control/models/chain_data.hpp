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

  // Newton–Euler recursion, link frames.
  std::array<Vec3, kMaxJoints> omega{};
  std::array<Vec3, kMaxJoints> omega_dot{};
  std::array<Vec3, kMaxJoints> accel{};   ///< linear acceleration of the frame origin
  std::array<Vec3, kMaxJoints> force{};   ///< force on link i from its parent
  std::array<Vec3, kMaxJoints> moment{};  ///< moment about the frame origin

  // Composite rigid bodies, link frames: mass, first moment, inertia about the origin.
  std::array<double, kMaxJoints> comp_mass{};
  std::array<Vec3, kMaxJoints> comp_h{};
  std::array<Mat3, kMaxJoints> comp_i{};

  // Coriolis matrix, spatial quantities in base axes at the base origin.
  std::array<Vec6, kMaxJoints> s{};      ///< joint motion subspace
  std::array<Vec6, kMaxJoints> s_dot{};  ///< its time derivative
  std::array<Vec6, kMaxJoints> v{};      ///< body spatial velocity
  std::array<Mat6, kMaxJoints> body_i{};
  Mat6 comp_inertia = Mat6::Zero();
  Mat6 comp_b = Mat6::Zero();

  // Forward dynamics.
  JointMatrix mass;
  JointVector bias;
  JointVector zero;
};

}  // namespace motion::control
