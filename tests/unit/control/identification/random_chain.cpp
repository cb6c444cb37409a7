#include "random_chain.hpp"

#include <Eigen/Geometry>

namespace motion::ident::test {

using control::Mat3;
using control::Vec3;

control::JointVector random_joint_vector(std::mt19937_64& rng, Eigen::Index n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  control::JointVector v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

Mat3 random_inertia(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(0.2, 1.0);
  // Second moments of the mass distribution along principal axes, all positive: the principal
  // moments Ixx = b + c etc. then satisfy the triangle inequality strictly.
  const double a = u(rng), b = u(rng), c = u(rng);
  const Vec3 moments(b + c, a + c, a + b);
  std::normal_distribution<double> g(0.0, 1.0);
  const Mat3 r = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  Mat3 i = scale * r * moments.asDiagonal() * r.transpose();
  return 0.5 * (i + i.transpose());
}

control::ChainModel random_chain(std::mt19937_64& rng, Eigen::Index dof, const JointTerms& terms) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> pos(0.1, 1.0);
  std::vector<control::ChainJointSpec> joints;
  for (Eigen::Index i = 0; i < dof; ++i) {
    control::ChainJointSpec s;
    s.name = "j" + std::to_string(i + 1);
    s.link_name = "l" + std::to_string(i + 1);
    s.type = i % 4 == 2 ? control::JointType::kPrismatic : control::JointType::kRevolute;
    s.origin_xyz_m = 0.4 * Vec3(u(rng), u(rng), u(rng));
    s.origin_rpy_rad = 3.0 * Vec3(u(rng), u(rng), u(rng));
    s.axis = i % 3 == 1 ? Vec3(u(rng), u(rng), u(rng)).normalized() : Vec3::Unit(static_cast<Eigen::Index>(i % 3));
    s.link.mass_kg = 0.5 + 4.0 * pos(rng);
    s.link.com_m = 0.3 * Vec3(u(rng), u(rng), u(rng));
    s.link.inertia_kgm2 = random_inertia(rng, 0.05);
    s.armature_kgm2 = 0.1 * pos(rng);
    s.friction.coulomb_nm = pos(rng);
    s.friction.static_nm = s.friction.coulomb_nm + pos(rng);
    s.friction.viscous_nm_s = pos(rng);
    s.friction.stribeck_velocity_rad_s = terms.stribeck_velocity_rad_s;
    s.friction.smoothing_rad_s = terms.smoothing_rad_s;
    joints.push_back(s);
  }
  return control::ChainModel("random", joints, Vec3(0.0, 0.0, -9.81));
}

}  // namespace motion::ident::test
