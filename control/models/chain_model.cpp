#include "control/models/chain_model.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>

#include "control/models/model_error.hpp"

namespace motion::control {

Mat3 rpy_rotation(const Vec3& rpy) noexcept {
  const double cr = std::cos(rpy.x()), sr = std::sin(rpy.x());
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Mat3 r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

void validate_inertia(const LinkInertia& inertia, const std::string& where) {
  if (!std::isfinite(inertia.mass_kg) || inertia.mass_kg <= 0.0) {
    std::ostringstream os;
    os << where << ": mass must be positive and finite, got " << inertia.mass_kg;
    throw ModelError(os.str());
  }
  if (!inertia.com_m.allFinite()) throw ModelError(where + ": centre of mass is not finite");
  const Mat3& i = inertia.inertia_kgm2;
  if (!i.allFinite()) throw ModelError(where + ": inertia is not finite");
  const double scale = std::fmax(i.cwiseAbs().maxCoeff(), 1e-300);
  if ((i - i.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    throw ModelError(where + ": inertia tensor is not symmetric");
  }
  const Eigen::LLT<Mat3> llt(i);
  if (llt.info() != Eigen::Success || i.diagonal().minCoeff() <= 0.0) {
    std::ostringstream os;
    os << where << ": inertia tensor is not positive definite (ixx=" << i(0, 0) << " iyy=" << i(1, 1)
       << " izz=" << i(2, 2) << " ixy=" << i(0, 1) << " ixz=" << i(0, 2) << " iyz=" << i(1, 2) << ")";
    throw ModelError(os.str());
  }
}

ChainModel::ChainModel(std::string name, const std::vector<ChainJointSpec>& joints, const Vec3& gravity_m_s2,
                       const std::string& source)
    : name_(std::move(name)), gravity_(gravity_m_s2) {
  if (joints.empty()) throw ModelError(source + ": model '" + name_ + "' has no movable joints");
  if (joints.size() > static_cast<std::size_t>(kMaxJoints)) {
    throw ModelError(source + ": model '" + name_ + "' has " + std::to_string(joints.size()) +
                     " movable joints, at most " + std::to_string(kMaxJoints) + " are supported");
  }
  if (!gravity_.allFinite()) throw ModelError(source + ": gravity is not finite");
  n_ = static_cast<Eigen::Index>(joints.size());
  for (Eigen::Index k = 0; k < n_; ++k) {
    const ChainJointSpec& j = joints[static_cast<std::size_t>(k)];
    const std::string joint_where = source + ": joint '" + j.name + "'";
    if (!j.axis.allFinite() || j.axis.norm() < 1e-12) throw ModelError(joint_where + ": axis has zero length");
    if (!j.origin_xyz_m.allFinite() || !j.origin_rpy_rad.allFinite()) {
      throw ModelError(joint_where + ": origin is not finite");
    }
    if (!std::isfinite(j.armature_kgm2) || j.armature_kgm2 < 0.0) {
      throw ModelError(joint_where + ": armature must be non-negative");
    }
    validate_inertia(j.link, source + ": link '" + j.link_name + "'");
    specs_[k] = j;
    type_[k] = j.type;
    origin_r_[k] = rpy_rotation(j.origin_rpy_rad);
    origin_p_[k] = j.origin_xyz_m;
    axis_[k] = j.axis.normalized();
    axis_kind_[k] = axis_[k] == Vec3::UnitX()   ? AxisKind::kX
                    : axis_[k] == Vec3::UnitY() ? AxisKind::kY
                    : axis_[k] == Vec3::UnitZ() ? AxisKind::kZ
                                                : AxisKind::kGeneral;
    mass_[k] = j.link.mass_kg;
    com_[k] = j.link.com_m;
    h_[k] = j.link.mass_kg * j.link.com_m;
    i_com_[k] = j.link.inertia_kgm2;
    // Parallel-axis theorem: I_O = I_c − m [c]×².
    const Mat3 cx = skew(j.link.com_m);
    i_origin_[k] = j.link.inertia_kgm2 - j.link.mass_kg * (cx * cx);
    armature_[k] = j.armature_kgm2;
  }
  dh_ = make_dh_chain(*this);
}

}  // namespace motion::control
