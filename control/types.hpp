#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "rt/capacities.hpp"

namespace motion::control {

/// Compile-time maximum joints per group: every vector and matrix below has a fixed capacity,
/// so resizing within it never touches the heap.
inline constexpr int kMaxJoints = static_cast<int>(rt::kMaxAxes);

using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;

/// Desired motion at one instant: position, velocity, acceleration per joint (rad, rad/s, rad/s²).
struct JointReference {
  JointVector position;
  JointVector velocity;
  JointVector acceleration;
  void resize(Eigen::Index n) {
    position.setZero(n);
    velocity.setZero(n);
    acceleration.setZero(n);
  }
};

/// What a law knows about the plant at one instant (estimates, never raw differences).
struct JointState {
  JointVector position;
  JointVector velocity;
  void resize(Eigen::Index n) {
    position.setZero(n);
    velocity.setZero(n);
  }
};

/// True when every entry is finite. RT-safe.
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  return m.allFinite();
}

}  // namespace motion::control
