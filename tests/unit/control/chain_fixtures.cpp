#include "chain_fixtures.hpp"

#include <string>
#include <vector>

namespace motion::control::test {

JointVector random_vector(std::mt19937_64& rng, Eigen::Index n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  JointVector v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

ChainModel random_chain(std::mt19937_64& rng, int n, bool armature) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 3);
  const double quarter = 1.5707963267948966;
  auto direction = [&] {
    Vec3 v;
    do {
      v = Vec3(u(rng), u(rng), u(rng));
    } while (v.norm() < 0.2);
    return Vec3(v.normalized());
  };
  std::vector<ChainJointSpec> joints;
  Vec3 parent_axis = Vec3::UnitZ();  // the base's: joint 0 is placed against it
  for (int i = 0; i < n; ++i) {
    ChainJointSpec j;
    j.name = "joint" + std::to_string(i);
    j.link_name = "link" + std::to_string(i);
    j.type = pick(rng) == 0 ? JointType::kPrismatic : JointType::kRevolute;
    j.axis = pick(rng) < 2 ? Vec3(Vec3::Unit(pick(rng) % 3)) : direction();
    switch (pick(rng)) {
      case 0:  // general
        j.origin_rpy_rad = Vec3(3.0 * u(rng), 1.5 * u(rng), 3.0 * u(rng));
        j.origin_xyz_m = 0.5 * Vec3(u(rng), u(rng), u(rng));
        break;
      case 1:  // parallel to the parent's axis
        j.axis = parent_axis;
        j.origin_xyz_m = 0.5 * Vec3(u(rng), u(rng), u(rng));
        break;
      case 2:  // intersecting it, turned by quarter turns
        j.origin_rpy_rad = quarter * Vec3(pick(rng), pick(rng), pick(rng));
        break;
      default:  // on the same line
        j.axis = parent_axis;
        j.origin_xyz_m = 0.4 * u(rng) * parent_axis;
        break;
    }
    j.link.mass_kg = 0.2 + 4.0 * (0.5 + 0.5 * u(rng));
    j.link.com_m = 0.3 * Vec3(u(rng), u(rng), u(rng));
    Mat3 a;
    for (Eigen::Index r = 0; r < 3; ++r)
      for (Eigen::Index c = 0; c < 3; ++c) a(r, c) = 0.2 * u(rng);
    j.link.inertia_kgm2 = a * a.transpose() + 0.01 * Mat3::Identity();
    j.armature_kgm2 = armature ? 0.05 * (1.0 + u(rng)) : 0.0;
    parent_axis = j.axis.normalized();
    joints.push_back(j);
  }
  return ChainModel("random", joints, 9.81 * direction());
}

}  // namespace motion::control::test
