#pragma once

#include <cstdint>

#include "control/types.hpp"

namespace motion::control {

enum class LawStatus : std::uint8_t {
  kOk = 0,
  kSaturated = 1,  ///< at least one output was clipped to its torque limit (states did not wind up)
  kNonFinite = 2,  ///< an input or output was NaN/Inf; `tau` is zeroed and must not be sent
};

/// A control law for one joint group: update(reference, state) → torque.
/// Every law owns its workspace and clips to its torque limits with anti-windup of its states.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual Eigen::Index dof() const noexcept = 0;
  /// Clears integrators and adaptive states so the next update starts bumplessly. RT-safe.
  virtual void reset(const JointState& state) noexcept = 0;
  /// Torque for this cycle; `dt_s` is the control period. RT-safe.
  virtual LawStatus update(const JointReference& reference, const JointState& state, double dt_s,
                           JointVector& tau_nm) noexcept = 0;
};

/// Per-joint saturation record of one clip: +1 clipped at +limit, −1 at −limit, 0 free.
struct Saturation {
  int side[kMaxJoints] = {};
  bool any = false;
};

/// Clips τ to ±limit in place and records which side each joint hit: the one torque clip of
/// the laws, the elastic-joint laws and the axis group. RT-safe.
template <typename Tau, typename Limit>
Saturation saturate(Eigen::MatrixBase<Tau>& tau, const Eigen::MatrixBase<Limit>& limit) noexcept {
  Saturation s;
  for (Eigen::Index i = 0; i < tau.size(); ++i) {
    if (tau[i] > limit[i]) {
      tau[i] = limit[i];
      s.side[i] = 1;
      s.any = true;
    } else if (tau[i] < -limit[i]) {
      tau[i] = -limit[i];
      s.side[i] = -1;
      s.any = true;
    }
  }
  return s;
}

}  // namespace motion::control
