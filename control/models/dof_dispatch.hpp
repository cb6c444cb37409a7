#pragma once

#include <type_traits>

#include "control/types.hpp"

namespace motion::control {

/// Calls f(std::integral_constant<int, N>{}) with N = n, so a chain algorithm runs a body
/// compiled for its exact joint count (fixed-size loops and arrays, nothing sized at run time).
/// n must lie in [1, kMaxJoints], as every ChainModel's does. RT-safe if f is.
template <typename F>
inline void with_fixed_dof(Eigen::Index n, F&& f) noexcept {
  static_assert(kMaxJoints == 8, "one case per joint count up to kMaxJoints");
  switch (n) {
    case 1: f(std::integral_constant<int, 1>{}); break;
    case 2: f(std::integral_constant<int, 2>{}); break;
    case 3: f(std::integral_constant<int, 3>{}); break;
    case 4: f(std::integral_constant<int, 4>{}); break;
    case 5: f(std::integral_constant<int, 5>{}); break;
    case 6: f(std::integral_constant<int, 6>{}); break;
    case 7: f(std::integral_constant<int, 7>{}); break;
    case 8: f(std::integral_constant<int, 8>{}); break;
    default: break;
  }
}

}  // namespace motion::control
