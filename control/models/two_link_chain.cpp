#include "control/models/two_link_chain.hpp"

namespace motion::control {

ChainModel two_link_chain(const TwoLinkParams& p, bool include_rotors) {
  ChainJointSpec j1;
  j1.name = "shoulder";
  j1.link_name = "upper_arm";
  j1.axis = Vec3::UnitZ();
  const double m = p.m1 + p.mr2;
  const double c = (p.m1 * p.d1 + p.mr2 * p.l1) / m;
  j1.link.mass_kg = m;
  j1.link.com_m = Vec3(c, 0.0, 0.0);
  const double izz = p.i1 + p.m1 * (p.d1 - c) * (p.d1 - c) + p.mr2 * (p.l1 - c) * (p.l1 - c);
  j1.link.inertia_kgm2 = Vec3(1e-3, izz, izz).asDiagonal();
  j1.armature_kgm2 = include_rotors ? p.jm1 : 0.0;

  ChainJointSpec j2;
  j2.name = "elbow";
  j2.link_name = "forearm";
  j2.origin_xyz_m = Vec3(p.l1, 0.0, 0.0);
  j2.axis = Vec3::UnitZ();
  j2.link.mass_kg = p.m2;
  j2.link.com_m = Vec3(p.d2, 0.0, 0.0);
  j2.link.inertia_kgm2 = Vec3(1e-4, p.i2, p.i2).asDiagonal();
  j2.armature_kgm2 = include_rotors ? p.jm2 : 0.0;
  return ChainModel("two_link", {j1, j2}, Vec3(0.0, -p.gravity, 0.0));
}

}  // namespace motion::control
