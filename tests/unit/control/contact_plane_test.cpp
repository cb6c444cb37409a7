#include "control/environment/contact_plane.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace motion::control {
namespace {

ContactPlaneParams table() {
  ContactPlaneParams p;
  p.point_m = Vec3(0.0, 0.0, 0.2);
  p.normal = Vec3(0.0, 0.0, 2.0);  // not unit on purpose: the plane normalises it
  p.stiffness_n_m = 5e4;
  p.damping_n_s_m = 100.0;
  p.friction_coefficient = 0.4;
  p.friction_velocity_m_s = 1e-3;
  return p;
}

TEST(ContactPlane, NoForceInFreeSpaceOrOnTheSurface) {
  const ContactPlane plane(table());
  EXPECT_FALSE(plane.force(Vec3(0.1, 0.0, 0.25), Vec3(0.0, 0.0, -1.0)).in_contact);
  const ContactForce on = plane.force(Vec3(0.1, 0.0, 0.2), Vec3(0.0, 0.0, -1.0));
  EXPECT_FALSE(on.in_contact);
  EXPECT_EQ(on.force_n, Vec3::Zero());
}

TEST(ContactPlane, StaticPenetrationGivesTheSpringForceAlongTheNormal) {
  const ContactPlane plane(table());
  const double depth = 1e-3;
  const ContactForce f = plane.force(Vec3(0.3, -0.1, 0.2 - depth), Vec3::Zero());
  ASSERT_TRUE(f.in_contact);
  EXPECT_DOUBLE_EQ(f.penetration_m, depth);
  EXPECT_NEAR(f.force_n.z(), 5e4 * depth, 1e-9);
  EXPECT_EQ(f.force_n.x(), 0.0);
  EXPECT_EQ(f.force_n.y(), 0.0);
}

TEST(ContactPlane, DampingOpposesTheNormalRateAndNeverPulls) {
  const ContactPlane plane(table());
  const Vec3 p(0.0, 0.0, 0.2 - 1e-3);
  EXPECT_NEAR(plane.force(p, Vec3(0.0, 0.0, -0.1)).force_n.z(), 50.0 + 10.0, 1e-9);
  EXPECT_NEAR(plane.force(p, Vec3(0.0, 0.0, 0.1)).force_n.z(), 50.0 - 10.0, 1e-9);
  // Leaving fast: the damper would pull; the surface does not.
  EXPECT_EQ(plane.force(p, Vec3(0.0, 0.0, 10.0)).force_n.z(), 0.0);
}

TEST(ContactPlane, SlidingFrictionIsCoulombAndOpposesTheSlip) {
  const ContactPlane plane(table());
  const Vec3 p(0.0, 0.0, 0.2 - 2e-3);
  const Vec3 v(0.3, -0.4, 0.0);  // 0.5 m/s along the surface
  const ContactForce f = plane.force(p, v);
  const double fn = f.force_n.z();
  const Vec3 ft(f.force_n.x(), f.force_n.y(), 0.0);
  EXPECT_NEAR(ft.norm(), 0.4 * fn, 1e-9);
  EXPECT_NEAR(ft.normalized().dot(-v.normalized()), 1.0, 1e-12);
}

TEST(ContactPlane, FrictionIsBoundedAndLinearBelowTheRegularisationSpeed) {
  const ContactPlane plane(table());
  const Vec3 p(0.0, 0.0, 0.2 - 2e-3);
  const double slow = 2.5e-4;  // a quarter of friction_velocity_m_s
  const ContactForce f = plane.force(p, Vec3(slow, 0.0, 0.0));
  EXPECT_NEAR(-f.force_n.x(), 0.4 * f.force_n.z() * 0.25, 1e-9);
  EXPECT_EQ(plane.force(p, Vec3::Zero()).force_n.x(), 0.0);
}

TEST(ContactPlane, NonFiniteStateGivesNoForce) {
  const ContactPlane plane(table());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(plane.force(Vec3(0.0, 0.0, nan), Vec3::Zero()).in_contact);
}

TEST(ContactPlane, RefusesBadParameters) {
  auto bad = [](auto edit) {
    ContactPlaneParams p = table();
    edit(p);
    return p;
  };
  EXPECT_THROW(ContactPlane(bad([](auto& p) { p.normal = Vec3::Zero(); })), std::invalid_argument);
  EXPECT_THROW(ContactPlane(bad([](auto& p) { p.stiffness_n_m = 0.0; })), std::invalid_argument);
  EXPECT_THROW(ContactPlane(bad([](auto& p) { p.damping_n_s_m = -1.0; })), std::invalid_argument);
  EXPECT_THROW(ContactPlane(bad([](auto& p) { p.friction_coefficient = std::nan(""); })), std::invalid_argument);
  EXPECT_THROW(ContactPlane(bad([](auto& p) { p.friction_velocity_m_s = 0.0; })), std::invalid_argument);
}

}  // namespace
}  // namespace motion::control
