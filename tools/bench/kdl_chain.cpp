#include "tools/bench/kdl_chain.hpp"

#include <memory>
#include <stdexcept>

#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <urdf_parser/urdf_parser.h>

namespace motion::bench {
namespace {

KDL::Frame to_frame(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  return KDL::Frame(KDL::Rotation::Quaternion(r.x, r.y, r.z, r.w),
                    KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

/// A URDF inertial in its link's frame: the centre of mass at the inertial origin, the inertia
/// tensor (given in the inertial frame) turned into link axes about that centre.
KDL::RigidBodyInertia to_inertia(const urdf::Inertial& in) {
  const KDL::Frame origin = to_frame(in.origin);
  const KDL::RotationalInertia about_com(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
  // KDL rotates a rigid-body inertia but not a bare rotational one; with zero mass the two agree.
  const KDL::RigidBodyInertia turned = origin.M * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), about_com);
  return KDL::RigidBodyInertia(in.mass, origin.p, turned.getRotationalInertia());
}

KDL::Joint to_joint(const urdf::Joint& joint, const KDL::Frame& origin) {
  const KDL::Vector axis = origin.M * KDL::Vector(joint.axis.x, joint.axis.y, joint.axis.z);
  switch (joint.type) {
    case urdf::Joint::FIXED:
      return KDL::Joint(joint.name, KDL::Joint::Fixed);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(joint.name, origin.p, axis, KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(joint.name, origin.p, axis, KDL::Joint::TransAxis);
    default:
      throw std::runtime_error("joint '" + joint.name + "': unsupported type");
  }
}

void add_children(const urdf::ModelInterface& model, const urdf::Link& link, KDL::Tree& tree) {
  for (const auto& joint : link.child_joints) {
    const urdf::LinkConstSharedPtr child = model.getLink(joint->child_link_name);
    if (!child) throw std::runtime_error("joint '" + joint->name + "': child link missing");
    const KDL::Frame origin = to_frame(joint->parent_to_joint_origin_transform);
    const KDL::RigidBodyInertia inertia = child->inertial ? to_inertia(*child->inertial) : KDL::RigidBodyInertia::Zero();
    tree.addSegment(KDL::Segment(child->name, to_joint(*joint, origin), origin, inertia), link.name);
    add_children(model, *child, tree);
  }
}

}  // namespace

KDL::Tree kdl_tree_from_urdf(const std::string& path) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) throw std::runtime_error(path + ": not a readable URDF document");
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw std::runtime_error(path + ": no root link");
  KDL::Tree tree(root->name);
  add_children(*model, *root, tree);
  return tree;
}

KDL::Chain kdl_chain_from_urdf(const std::string& path, const std::string& tip_link) {
  const KDL::Tree tree = kdl_tree_from_urdf(path);
  KDL::Chain chain;
  if (!tree.getChain(tree.getRootSegment()->first, tip_link, chain)) {
    throw std::runtime_error(path + ": no chain from the root to link '" + tip_link + "'");
  }
  return chain;
}

KDL::Chain to_kdl(const control::ChainModel& model) {
  KDL::Chain chain;
  for (Eigen::Index i = 0; i < model.dof(); ++i) {
    const control::Mat3& r = model.origin_rotation(i);
    const control::Vec3& p = model.origin_translation(i);
    const KDL::Frame origin(
        KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
        KDL::Vector(p.x(), p.y(), p.z()));
    const control::Vec3& a = model.axis(i);
    const KDL::Joint::JointType type =
        model.type(i) == control::JointType::kRevolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis;
    const KDL::Joint joint(model.spec(i).name, origin.p, origin.M * KDL::Vector(a.x(), a.y(), a.z()), type, 1.0, 0.0,
                           model.armature(i));
    const control::Mat3& ic = model.inertia_com(i);
    const control::Vec3& c = model.com(i);
    const KDL::RigidBodyInertia inertia(
        model.mass(i), KDL::Vector(c.x(), c.y(), c.z()),
        KDL::RotationalInertia(ic(0, 0), ic(1, 1), ic(2, 2), ic(0, 1), ic(0, 2), ic(1, 2)));
    chain.addSegment(KDL::Segment(model.spec(i).link_name, joint, origin, inertia));
  }
  return chain;
}

}  // namespace motion::bench
