#include "control/identification/physical_parameters.hpp"

#include <algorithm>
#include <vector>

namespace motion::ident {

using control::ChainJointSpec;
using control::ChainModel;
using control::Mat3;
using control::Vec3;

Eigen::VectorXd parameters_of(const ChainModel& model, const ParameterLayout& layout, const control::JointVector* offset_nm) {
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(layout.size());
  for (Eigen::Index i = 0; i < model.dof(); ++i) {
    const Vec3& h = model.first_moment(i);
    const Mat3& io = model.inertia_origin(i);
    const double link[kInertialPerLink] = {model.mass(i), h.x(), h.y(), h.z(), io(0, 0), io(0, 1), io(0, 2), io(1, 1), io(1, 2), io(2, 2)};
    for (int k = 0; k < kInertialPerLink; ++k) pi[i * kInertialPerLink + k] = link[k];
    const control::FrictionParams& f = model.spec(i).friction;
    const double values[kJointTermCount] = {f.coulomb_nm, f.viscous_nm_s, offset_nm != nullptr ? (*offset_nm)[i] : 0.0,
                                            std::max(0.0, f.static_nm - f.coulomb_nm), model.armature(i)};
    for (int t = 0; t < kJointTermCount; ++t) {
      const Eigen::Index k = layout.term(i, static_cast<JointTerm>(t));
      if (k >= 0) pi[k] = values[t];
    }
  }
  return pi;
}

ChainModel model_with(const ChainModel& kinematics, const ParameterLayout& layout, const Eigen::VectorXd& pi) {
  std::vector<ChainJointSpec> specs;
  for (Eigen::Index i = 0; i < kinematics.dof(); ++i) {
    ChainJointSpec s = kinematics.spec(i);
    const double* p = pi.data() + i * kInertialPerLink;
    const double m = p[0];
    const Vec3 c = m > 0.0 ? Vec3(Vec3(p[1], p[2], p[3]) / m) : Vec3(Vec3::Zero());
    Mat3 io;
    io << p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9];
    // Back to the centre of mass: I_c = I_O + m [c]×² (the parallel-axis theorem inverted).
    const Mat3 cx = control::skew(c);
    s.link.mass_kg = m;
    s.link.com_m = c;
    s.link.inertia_kgm2 = io + m * (cx * cx);
    const auto value = [&](JointTerm t, double keep) {
      const Eigen::Index k = layout.term(i, t);
      return k >= 0 ? pi[k] : keep;
    };
    const double stribeck = std::max(0.0, s.friction.static_nm - s.friction.coulomb_nm);
    s.friction.coulomb_nm = std::max(0.0, value(JointTerm::kCoulomb, s.friction.coulomb_nm));
    s.friction.viscous_nm_s = std::max(0.0, value(JointTerm::kViscous, s.friction.viscous_nm_s));
    s.friction.static_nm = s.friction.coulomb_nm + std::max(0.0, value(JointTerm::kStribeck, stribeck));
    s.friction.stribeck_velocity_rad_s = layout.terms(i).stribeck_velocity_rad_s;
    s.friction.smoothing_rad_s = layout.terms(i).smoothing_rad_s;
    s.armature_kgm2 = std::max(0.0, value(JointTerm::kArmature, s.armature_kgm2));
    specs.push_back(s);
  }
  return ChainModel(kinematics.name(), specs, kinematics.gravity(), "identified parameters");
}

double offset_of(const ParameterLayout& layout, const Eigen::VectorXd& pi, Eigen::Index joint) noexcept {
  const Eigen::Index k = layout.term(joint, JointTerm::kOffset);
  return k >= 0 ? pi[k] : 0.0;
}

}  // namespace motion::ident
