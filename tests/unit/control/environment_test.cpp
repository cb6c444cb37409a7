// Several planes acting on one tool point: forces add, penetration is the deepest, the stored
// energy is the springs' potential.
#include <gtest/gtest.h>

#include <stdexcept>

#include "control/environment/environment.hpp"

namespace motion::control {
namespace {

ContactPlaneParams plane(const Vec3& point, const Vec3& normal, double k) {
  ContactPlaneParams p;
  p.point_m = point;
  p.normal = normal;
  p.stiffness_n_m = k;
  p.damping_n_s_m = 20.0;
  p.friction_coefficient = 0.5;
  return p;
}

TEST(Environment, EmptyIsFreeSpace) {
  const Environment e;
  const EnvironmentContact c = e.contact(Vec3(0.1, -3.0, 2.0), Vec3(1.0, 0.0, 0.0));
  EXPECT_FALSE(c.in_contact());
  EXPECT_EQ(c.force_n, Vec3::Zero());
  EXPECT_EQ(e.stored_energy(Vec3::Zero()), 0.0);
}

TEST(Environment, ForcesOfTheFloorAndAWallAddInTheCorner) {
  Environment e;
  const ContactPlaneParams floor = plane(Vec3::Zero(), Vec3::UnitZ(), 1e4);
  const ContactPlaneParams wall = plane(Vec3(0.5, 0.0, 0.0), -Vec3::UnitX(), 3e4);
  e.add(floor);
  e.add(wall);
  const Vec3 p(0.502, 0.1, -0.001), v(0.05, 0.2, -0.01);
  const EnvironmentContact c = e.contact(p, v);
  const ContactForce f_floor = ContactPlane(floor).force(p, v), f_wall = ContactPlane(wall).force(p, v);
  EXPECT_EQ(c.planes_in_contact, 2U);
  EXPECT_LT((c.force_n - (f_floor.force_n + f_wall.force_n)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(c.penetration_m, 0.002);
  // Only the floor touches a point away from the wall.
  EXPECT_EQ(e.contact(Vec3(0.2, 0.0, -0.001), v).planes_in_contact, 1U);
}

TEST(Environment, StoredEnergyIsThePotentialOfTheElasticForce) {
  Environment e;
  ContactPlaneParams floor = plane(Vec3(0.0, 0.0, 0.1), Vec3(0.0, 0.3, 1.0), 2e4);
  floor.damping_n_s_m = 0.0;
  e.add(floor);
  e.add(plane(Vec3(0.4, 0.0, 0.0), Vec3(-1.0, 0.0, 0.0), 1e4));
  const Vec3 p(0.403, 0.02, 0.098);
  // At rest the force is −∇E (finite differences).
  const Vec3 force = e.contact(p, Vec3::Zero()).force_n;
  for (int i = 0; i < 3; ++i) {
    const double h = 1e-7;
    Vec3 a = p, b = p;
    a[i] += h;
    b[i] -= h;
    EXPECT_NEAR(-(e.stored_energy(a) - e.stored_energy(b)) / (2 * h), force[i], 1e-5 * force.norm());
  }
}

TEST(Environment, HoldsAtMostItsCapacity) {
  Environment e;
  for (std::size_t i = 0; i < kMaxContactPlanes; ++i) e.add(plane(Vec3::Zero(), Vec3::UnitZ(), 1e3));
  EXPECT_THROW(e.add(plane(Vec3::Zero(), Vec3::UnitZ(), 1e3)), std::invalid_argument);
  ContactPlaneParams bad = plane(Vec3::Zero(), Vec3::Zero(), 1e3);
  Environment f;
  EXPECT_THROW(f.add(bad), std::invalid_argument);
  EXPECT_EQ(f.size(), 0U);
}

}  // namespace
}  // namespace motion::control
