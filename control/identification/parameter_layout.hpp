#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "control/models/chain_model.hpp"

namespace motion::ident {

using control::kMaxJoints;

/// The ten inertial parameters of one link, in the link's frame: the mass, the first moment
/// m·c, and the inertia about the link frame's origin (not the centre of mass), in the order
/// they take in π. The dynamics are linear in exactly these.
enum class Inertial : int { kMass, kMx, kMy, kMz, kIxx, kIxy, kIxz, kIyy, kIyz, kIzz };
inline constexpr int kInertialPerLink = 10;

/// The joint-side terms identified with the links, each optional per joint:
///   τ_j += fc·sgnε(q̇) + fv·q̇ + fo + fs·e^{−(q̇/vs)²}·sgnε(q̇) + ia·q̈,
/// with sgnε(v) = tanh(v/ε), the smoothed sign of control/models/friction.hpp, so that the
/// identified friction is the one the plant and the feedforward evaluate (fs = Fs − Fc).
struct JointTerms {
  bool coulomb = true;
  bool viscous = true;
  bool offset = true;    ///< a constant torque: drive bias, cable and gravity-compensation spring
  bool stribeck = false;  ///< only where the data dwell at low speed (see stribeck_excited)
  bool armature = true;
  double stribeck_velocity_rad_s = 0.1;  ///< vs, fixed (it enters nonlinearly)
  double smoothing_rad_s = 0.01;         ///< ε
};

enum class JointTerm : int { kCoulomb, kViscous, kOffset, kStribeck, kArmature };
inline constexpr int kJointTermCount = 5;

/// Where each parameter of π sits: the links' ten inertial parameters first (link 1 to n), then
/// each joint's enabled terms. Names for reports are short and 1-based: m3, mx3, Ixx3, fc3, fv3,
/// fo3, fs3, ia3.
class ParameterLayout {
 public:
  ParameterLayout() = default;
  /// Every joint with the same terms.
  ParameterLayout(Eigen::Index dof, const JointTerms& terms);
  ParameterLayout(Eigen::Index dof, const std::array<JointTerms, kMaxJoints>& terms);

  Eigen::Index dof() const noexcept { return dof_; }
  Eigen::Index size() const noexcept { return size_; }
  Eigen::Index inertial(Eigen::Index link, Inertial p) const noexcept {
    return link * kInertialPerLink + static_cast<int>(p);
  }
  /// Index of a joint term in π, or −1 if the joint does not have it.
  Eigen::Index term(Eigen::Index joint, JointTerm t) const noexcept { return term_[joint][static_cast<std::size_t>(t)]; }
  const JointTerms& terms(Eigen::Index joint) const noexcept { return terms_[joint]; }
  std::string name(Eigen::Index k) const;

 private:
  Eigen::Index dof_ = 0;
  Eigen::Index size_ = 0;
  std::array<JointTerms, kMaxJoints> terms_{};
  std::array<std::array<Eigen::Index, kJointTermCount>, kMaxJoints> term_{};
};

}  // namespace motion::ident
