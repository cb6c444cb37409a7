#include "control/io/urdf_loader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>
#include <urdf_parser/urdf_parser.h>

#include "control/models/model_error.hpp"

namespace motion::control {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

/// Fixed-axis roll-pitch-yaw of a rotation (inverse of rpy_rotation).
Vec3 rotation_rpy(const Mat3& r) {
  return Vec3(std::atan2(r(2, 1), r(2, 2)), std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0))),
              std::atan2(r(1, 0), r(0, 0)));
}

/// Sums two bodies given in the same frame.
LinkInertia combine(const LinkInertia& a, const LinkInertia& b) {
  LinkInertia out;
  out.mass_kg = a.mass_kg + b.mass_kg;
  if (out.mass_kg <= 0.0) return out;
  out.com_m = (a.mass_kg * a.com_m + b.mass_kg * b.com_m) / out.mass_kg;
  const Mat3 da = skew(a.com_m - out.com_m);
  const Mat3 db = skew(b.com_m - out.com_m);
  out.inertia_kgm2 = a.inertia_kgm2 - a.mass_kg * (da * da) + b.inertia_kgm2 - b.mass_kg * (db * db);
  return out;
}

class Walker {
 public:
  Walker(const urdf::ModelInterface& model, std::string source) : model_(model), source_(std::move(source)) {}

  std::vector<ChainJointSpec> walk() {
    const urdf::LinkConstSharedPtr root = model_.getRoot();
    if (!root) throw ModelError(source_ + ": URDF has no root link");
    visit(*root, Eigen::Isometry3d::Identity(), -1);
    return std::move(joints_);
  }

 private:
  /// Inertia of a URDF link in its own frame, validated; massless if it has none.
  LinkInertia link_inertia(const urdf::Link& link) const {
    LinkInertia out;
    if (!link.inertial) return out;
    const urdf::Inertial& in = *link.inertial;
    out.mass_kg = in.mass;
    Mat3 i;
    i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Isometry3d t = to_isometry(in.origin);
    out.com_m = t.translation();
    out.inertia_kgm2 = t.linear() * i * t.linear().transpose();
    validate_inertia(out, source_ + ": link '" + link.name + "'");
    return out;
  }

  /// <dynamics friction damping>: Coulomb and viscous friction, both non-negative.
  FrictionParams joint_friction(const urdf::JointDynamics& dynamics, const std::string& joint) const {
    if (!std::isfinite(dynamics.friction) || dynamics.friction < 0.0 || !std::isfinite(dynamics.damping) ||
        dynamics.damping < 0.0) {
      std::ostringstream os;
      os << source_ << ": joint '" << joint << "': <dynamics> friction and damping must be non-negative (friction="
         << dynamics.friction << " damping=" << dynamics.damping << ")";
      throw ModelError(os.str());
    }
    FrictionParams f;
    f.coulomb_nm = dynamics.friction;
    f.static_nm = dynamics.friction;  // no Stribeck bump: URDF gives none
    f.viscous_nm_s = dynamics.damping;
    return f;
  }

  bool has_movable_descendant(const urdf::Link& link) const {
    for (const auto& joint : link.child_joints) {
      if (joint->type != urdf::Joint::FIXED) return true;
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      if (child && has_movable_descendant(*child)) return true;
    }
    return false;
  }

  /// `in_moving` is this link's frame in the frame of the moving link `owner` (−1 = base).
  void visit(const urdf::Link& link, const Eigen::Isometry3d& in_moving, int owner) {
    if (owner >= 0 && link.inertial) {
      LinkInertia part = link_inertia(link);
      part.com_m = in_moving * part.com_m;
      part.inertia_kgm2 = in_moving.linear() * part.inertia_kgm2 * in_moving.linear().transpose();
      LinkInertia& target = joints_[static_cast<std::size_t>(owner)].link;
      target = combine(target, part);
    } else if (owner < 0 && link.inertial) {
      (void)link_inertia(link);  // validated for the error message, but a fixed base carries it
    }
    int movable_branches = 0;
    for (const auto& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      if (!child) throw ModelError(source_ + ": joint '" + joint->name + "': child link missing");
      if (joint->type != urdf::Joint::FIXED || has_movable_descendant(*child)) ++movable_branches;
    }
    if (movable_branches > 1) {
      throw ModelError(source_ + ": link '" + link.name + "': the chain branches (only serial chains are supported)");
    }
    for (const auto& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      const Eigen::Isometry3d origin = in_moving * to_isometry(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          visit(*child, origin, owner);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          ChainJointSpec spec;
          spec.name = joint->name;
          spec.link_name = child->name;
          spec.type = joint->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
          spec.origin_xyz_m = origin.translation();
          spec.origin_rpy_rad = rotation_rpy(origin.linear());
          spec.axis = Vec3(joint->axis.x, joint->axis.y, joint->axis.z);
          if (!spec.axis.allFinite() || spec.axis.norm() < 1e-12) {
            throw ModelError(source_ + ": joint '" + joint->name + "': axis has zero length");
          }
          if (joint->limits) {
            spec.effort_limit = joint->limits->effort;
            spec.velocity_limit = joint->limits->velocity;
            if (joint->type != urdf::Joint::CONTINUOUS) {
              spec.position_lower = joint->limits->lower;
              spec.position_upper = joint->limits->upper;
            }
          }
          if (joint->dynamics) spec.friction = joint_friction(*joint->dynamics, joint->name);
          joints_.push_back(spec);
          visit(*child, Eigen::Isometry3d::Identity(), static_cast<int>(joints_.size() - 1));
          break;
        }
        default:
          throw ModelError(source_ + ": joint '" + joint->name + "': only revolute, continuous, prismatic and fixed joints are supported");
      }
    }
  }

  const urdf::ModelInterface& model_;
  std::string source_;
  std::vector<ChainJointSpec> joints_;
};

}  // namespace

ChainModel load_urdf_string(const std::string& xml, const std::string& source, const Vec3& gravity_m_s2) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw ModelError(source + ": not a valid URDF document");
  std::vector<ChainJointSpec> joints = Walker(*model, source).walk();
  return ChainModel(model->getName(), joints, gravity_m_s2, source);
}

ChainModel load_urdf(const std::string& path, const Vec3& gravity_m_s2) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_urdf_string(text.str(), path, gravity_m_s2);
}

}  // namespace motion::control
