#include "tools/bench/kdl_chain.hpp"

#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

namespace motion::bench {

using control::ChainModel;
using control::JointType;
using control::Mat3;
using control::Vec3;

KDL::Chain to_kdl(const ChainModel& model) {
  KDL::Chain chain;
  for (Eigen::Index i = 0; i < model.dof(); ++i) {
    const Mat3& r = model.origin_rotation(i);
    const Vec3& p = model.origin_translation(i);
    const KDL::Frame origin(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                            KDL::Vector(p.x(), p.y(), p.z()));
    chain.addSegment(KDL::Segment("origin_" + model.spec(i).name, KDL::Joint(KDL::Joint::Fixed), origin));
    const Vec3& a = model.axis(i);
    const KDL::Joint::JointType type =
        model.type(i) == JointType::kRevolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis;
    const KDL::Joint joint(model.spec(i).name, KDL::Vector::Zero(), KDL::Vector(a.x(), a.y(), a.z()), type);
    const Mat3& ic = model.inertia_com(i);
    const Vec3& c = model.com(i);
    const KDL::RigidBodyInertia inertia(
        model.mass(i), KDL::Vector(c.x(), c.y(), c.z()),
        KDL::RotationalInertia(ic(0, 0), ic(1, 1), ic(2, 2), ic(0, 1), ic(0, 2), ic(1, 2)));
    chain.addSegment(KDL::Segment(model.spec(i).link_name, joint, KDL::Frame::Identity(), inertia));
  }
  return chain;
}

}  // namespace motion::bench
