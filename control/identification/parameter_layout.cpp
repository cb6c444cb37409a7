#include "control/identification/parameter_layout.hpp"

#include <stdexcept>

namespace motion::ident {

ParameterLayout::ParameterLayout(Eigen::Index dof, const JointTerms& terms) : ParameterLayout(dof, [&] {
  std::array<JointTerms, kMaxJoints> all{};
  all.fill(terms);
  return all;
}()) {}

ParameterLayout::ParameterLayout(Eigen::Index dof, const std::array<JointTerms, kMaxJoints>& terms)
    : dof_(dof), terms_(terms) {
  if (dof < 1 || dof > kMaxJoints) throw std::invalid_argument("parameter layout: 1.." + std::to_string(kMaxJoints) + " joints");
  size_ = dof * kInertialPerLink;
  for (Eigen::Index j = 0; j < dof; ++j) {
    const JointTerms& t = terms_[j];
    if (t.smoothing_rad_s <= 0.0 || t.stribeck_velocity_rad_s <= 0.0) {
      throw std::invalid_argument("parameter layout: joint " + std::to_string(j + 1) + ": ε and vs must be positive");
    }
    const bool on[kJointTermCount] = {t.coulomb, t.viscous, t.offset, t.stribeck, t.armature};
    for (int k = 0; k < kJointTermCount; ++k) term_[j][static_cast<std::size_t>(k)] = on[k] ? size_++ : -1;
  }
}

std::string ParameterLayout::name(Eigen::Index k) const {
  if (k < 0 || k >= size_) return "?";
  if (k < dof_ * kInertialPerLink) {
    static const char* const kNames[kInertialPerLink] = {"m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
    return kNames[k % kInertialPerLink] + std::to_string(k / kInertialPerLink + 1);
  }
  static const char* const kTerms[kJointTermCount] = {"fc", "fv", "fo", "fs", "ia"};
  for (Eigen::Index j = 0; j < dof_; ++j) {
    for (int t = 0; t < kJointTermCount; ++t) {
      if (term_[j][static_cast<std::size_t>(t)] == k) return kTerms[t] + std::to_string(j + 1);
    }
  }
  return "?";
}

}  // namespace motion::ident
