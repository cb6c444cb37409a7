// The compliant mount and the gantry carrying it: statics in closed form, the linear modes'
// frequencies, energy and momentum conservation of the undamped, frictionless system.
#include <gtest/gtest.h>

#include <cmath>

#include "control/compliant/compliant_gantry_plant.hpp"

namespace motion::control {
namespace {

CompliantMountParams undamped_mount() {
  CompliantMountParams p;
  p.damping_n_s_m.setZero();
  p.rotational_damping_nm_s_rad.setZero();
  p.stiffness_n_m = Vec3(3.0e4, 4.0e4, 5.0e4);
  p.rotational_stiffness_nm_rad = Vec3(120.0, 150.0, 180.0);
  return p;
}

GantryParams frictionless_gantry(double gravity) {
  GantryParams g;
  g.gravity_m_s2 = gravity;
  return g;
}

/// RK4 of the tool alone on a flange held still.
ToolState step_tool(const CompliantMount& mount, const FlangeMotion& flange, ToolState s, const Vec3& g, double h) {
  auto advance = [](const ToolState& x, const ToolRate& r, double dt) {
    ToolState y = x;
    y.com_m += dt * r.com_velocity_m_s;
    y.com_velocity_m_s += dt * r.com_acceleration_m_s2;
    y.angular_velocity_rad_s += dt * r.angular_acceleration_rad_s2;
    y.orientation.coeffs() += dt * r.orientation_rate;
    y.orientation.normalize();
    return y;
  };
  const Vec3 none = Vec3::Zero();
  const ToolRate k1 = mount.rate(flange, s, g, none);
  const ToolRate k2 = mount.rate(flange, advance(s, k1, h / 2), g, none);
  const ToolRate k3 = mount.rate(flange, advance(s, k2, h / 2), g, none);
  const ToolRate k4 = mount.rate(flange, advance(s, k3, h), g, none);
  ToolRate sum;
  sum.com_velocity_m_s = (k1.com_velocity_m_s + 2 * k2.com_velocity_m_s + 2 * k3.com_velocity_m_s + k4.com_velocity_m_s) / 6;
  sum.com_acceleration_m_s2 =
      (k1.com_acceleration_m_s2 + 2 * k2.com_acceleration_m_s2 + 2 * k3.com_acceleration_m_s2 + k4.com_acceleration_m_s2) / 6;
  sum.angular_acceleration_rad_s2 = (k1.angular_acceleration_rad_s2 + 2 * k2.angular_acceleration_rad_s2 +
                                     2 * k3.angular_acceleration_rad_s2 + k4.angular_acceleration_rad_s2) /
                                    6;
  sum.orientation_rate = (k1.orientation_rate + 2 * k2.orientation_rate + 2 * k3.orientation_rate + k4.orientation_rate) / 6;
  return advance(s, sum, h);
}

TEST(CompliantMount, HangsWithTheWeightOnTheSpringsAndNoNetWrench) {
  const CompliantMount mount(undamped_mount());
  FlangeMotion flange;
  flange.position_m = Vec3(0.1, 0.2, 0.3);
  const Vec3 g(0.0, 0.0, -9.81);
  const ToolState tool = mount.equilibrium(flange, g);
  const ToolRate r = mount.rate(flange, tool, g, Vec3::Zero());
  EXPECT_LT(r.com_acceleration_m_s2.norm(), 1e-9);
  EXPECT_LT(r.angular_acceleration_rad_s2.norm(), 1e-9);
  // The translation springs carry the weight: δp = K⁻¹ m g.
  const Vec6 d = mount.deflection(flange, tool);
  const CompliantMountParams& p = mount.params();
  EXPECT_NEAR(d[2], -p.tool_mass_kg * 9.81 / p.stiffness_n_m.z(), 1e-12);
  EXPECT_NEAR(d[0], 0.0, 1e-15);
  // The CoM beside the compliance centre tilts the tool about y so that the CoM sinks; for a
  // small tilt K_r θ ≈ m g r_x.
  EXPECT_GT(d[4], 0.0);
  EXPECT_NEAR(d[4], p.tool_mass_kg * 9.81 * p.com_m.x() / p.rotational_stiffness_nm_rad.y(), 0.05 * d[4]);
  // And the flange carries the weight.
  EXPECT_NEAR(r.flange_force_n.z(), -p.tool_mass_kg * 9.81, 1e-9);
}

TEST(CompliantMount, UncoupledModesOscillateAtTheirClosedFormFrequencies) {
  // CoM at the compliance centre: each direction is its own oscillator, ω = √(k/m) and √(k_r/I).
  CompliantMountParams p = undamped_mount();
  p.com_m.setZero();
  const CompliantMount mount(p);
  const FlangeMotion flange;
  const Vec3 g = Vec3::Zero();
  struct Case {
    int axis;
    bool rotation;
    double omega;
  };
  for (const Case c : {Case{1, false, std::sqrt(p.stiffness_n_m.y() / p.tool_mass_kg)},
                       Case{0, true, std::sqrt(p.rotational_stiffness_nm_rad.x() / p.inertia_kgm2(0, 0))}}) {
    ToolState s;
    if (c.rotation) {
      s.angular_velocity_rad_s[c.axis] = 1e-3;
    } else {
      s.com_velocity_m_s[c.axis] = 1e-3;
    }
    const double h = 2e-5;
    // Count the zero crossings of the deflection over 0.5 s: half-periods of π/ω.
    int crossings = 0;
    double previous = 0.0, first = -1.0, last = -1.0;
    for (int k = 1; k <= 25000; ++k) {
      s = step_tool(mount, flange, s, g, h);
      const double x = mount.deflection(flange, s)[c.axis + (c.rotation ? 3 : 0)];
      if (k > 1 && ((previous < 0.0) != (x < 0.0))) {
        const double t = h * (k - 1 + previous / (previous - x));
        if (first < 0.0) first = t;
        last = t;
        ++crossings;
      }
      previous = x;
    }
    ASSERT_GE(crossings, 4);
    const double half_period = (last - first) / (crossings - 1);
    EXPECT_NEAR(half_period, M_PI / c.omega, 1e-4 * M_PI / c.omega) << "axis " << c.axis << (c.rotation ? " rot" : "");
  }
}

/// Shakes the tool on its mount with a few motor force pulses, then lets go.
void kick(CompliantGantryPlant& plant) {
  JointVector force(3);
  force << 400.0, -300.0, 500.0;
  for (int k = 0; k < 400; ++k) plant.step(5e-5, k < 200 ? force : JointVector(-force));
}

TEST(CompliantGantryPlant, UndampedFrictionlessMotionConservesEnergy) {
  CompliantGantryPlant plant(frictionless_gantry(9.81), undamped_mount());
  JointVector q(3), qd(3);
  q << 0.1, 0.2, 0.3;
  qd << 0.3, -0.2, 0.5;
  plant.reset(q, qd);
  kick(plant);
  ASSERT_GT(plant.displacement().tail<3>().norm(), 1e-3);  // the tool swings on its mount
  const double e0 = plant.energy();
  const JointVector force = JointVector::Zero(3);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    plant.step(5e-5, force);
    worst = std::max(worst, std::abs(plant.energy() - e0));
  }
  // RK4's error per step is O(h⁵ω⁵); over the run it stays far below a microjoule here.
  EXPECT_LT(worst, 1e-6);
}

TEST(CompliantGantryPlant, LinearMomentumIsConservedWithoutGravityOrMotorForce) {
  const GantryParams g = frictionless_gantry(0.0);
  const CompliantMountParams mp = undamped_mount();
  CompliantGantryPlant plant(g, mp);
  JointVector q(3), qd(3);
  q.setZero();
  qd << 0.2, -0.1, 0.3;
  plant.reset(q, qd);
  kick(plant);
  auto momentum = [&]() {
    Vec3 p = plant.tool().com_velocity_m_s * mp.tool_mass_kg;
    for (int i = 0; i < 3; ++i) p[i] += g.moving_mass_kg[i] * plant.velocity()[i];
    return p;
  };
  const Vec3 p0 = momentum();
  for (int k = 0; k < 4000; ++k) plant.step(1e-4, JointVector::Zero(3));
  // Each axis's moving mass counts everything it carries along its own direction only, so the
  // momentum balance holds axis by axis: M_i q̇_i + m v_c,i is constant.
  EXPECT_LT((momentum() - p0).norm(), 1e-9 * p0.norm());
}

}  // namespace
}  // namespace motion::control
