// The UR5 carrying the compliant mount: energy conservation of the undamped, frictionless cell
// with the joints free, and, with the arm held, the tool's translation mode and its static sag
// in the rotating flange frame against closed forms and CompliantMount::equilibrium.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "control/compliant/compliant_chain_plant.hpp"
#include "control/compliant/compliant_chain_scenario.hpp"
#include "control/io/urdf_loader.hpp"

namespace motion::control {
namespace {

/// The UR5 with every joint's reflected rotor inertia set to `armature` (a huge one holds the arm).
ChainModel ur5(double armature) {
  const ChainModel m = load_urdf(std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf");
  std::vector<ChainJointSpec> specs;
  for (Eigen::Index i = 0; i < m.dof(); ++i) {
    specs.push_back(m.spec(i));
    specs.back().armature_kgm2 = armature;
  }
  return ChainModel(m.name(), specs, m.gravity());
}

/// A pose where the flange's axes are far from the base's.
JointVector generic_pose() {
  JointVector q(6);
  q << 0.3, -1.1, 1.4, -1.9, -1.2, 0.4;
  return q;
}

CompliantMountParams anisotropic_mount(double zeta) {
  CompliantMountParams p;
  p.stiffness_n_m = Vec3(2.5e4, 4.0e4, 6.0e4);
  p.rotational_stiffness_nm_rad = Vec3(120.0, 150.0, 180.0);
  p.damping_n_s_m = 2.0 * zeta * (p.stiffness_n_m * p.tool_mass_kg).cwiseSqrt();
  p.rotational_damping_nm_s_rad = 2.0 * zeta * (p.rotational_stiffness_nm_rad * 0.03).cwiseSqrt();
  return p;
}

TEST(CompliantChainPlant, UndampedFrictionlessCellConservesEnergyWithZeroTorque) {
  CompliantChainPlant plant(ur5(0.1), JointFriction{}, anisotropic_mount(0.0), mount_on_flange());
  JointVector qd(6);
  qd << 0.4, -0.3, 0.5, 0.6, -0.5, 0.8;
  plant.reset(generic_pose(), qd);
  ToolState tool = plant.tool();
  tool.com_m += Vec3(1e-3, -2e-3, 1.5e-3);  // deflected, so the springs work on the chain
  tool.angular_velocity_rad_s += Vec3(0.5, -0.3, 0.2);
  plant.reset(generic_pose(), qd, tool);
  const double e0 = plant.energy();
  const JointVector zero = JointVector::Zero(6);
  double worst = 0.0, swing = 0.0;
  const JointVector q0 = plant.position();
  for (int k = 0; k < 5000; ++k) {  // 0.5 s: the arm falls and swings, the tool rings
    plant.step(1e-4, zero);
    worst = std::max(worst, std::abs(plant.energy() - e0));
    swing = std::max(swing, (plant.position() - q0).norm());
  }
  EXPECT_GT(swing, 0.1);  // the chain really moved, through the mount's wrench among others
  EXPECT_LT(worst, 1e-6 * std::abs(e0) + 1e-6);
}

TEST(CompliantChainPlant, ToolTranslationRingsAtSqrtKOverMAlongAFlangeAxis) {
  // The tool's centre of mass at the compliance centre decouples the translations from the
  // rotations; the arm held by a huge armature and its holding torque.
  CompliantMountParams p = anisotropic_mount(0.0);
  p.com_m.setZero();
  CompliantChainPlant plant(ur5(1e9), JointFriction{}, p, mount_on_flange());
  const JointVector q = generic_pose();
  plant.reset(q, JointVector::Zero(6));
  const JointVector hold = plant.holding_torque();
  const FlangeMotion flange = plant.flange();
  const Vec6 rest = plant.mount().deflection(flange, plant.tool());
  const double amplitude = 1e-4;
  for (int axis = 0; axis < 3; ++axis) {
    plant.reset(q, JointVector::Zero(6));
    ToolState tool = plant.tool();
    tool.com_m += amplitude * flange.rotation.col(axis);  // along the flange's axis, not the base's
    plant.reset(q, JointVector::Zero(6), tool);
    const double h = 2e-5, expected_hz = std::sqrt(p.stiffness_n_m[axis] / p.tool_mass_kg) / (2.0 * std::numbers::pi);
    double previous = amplitude, first = -1.0, last = -1.0, off_axis = 0.0;
    int crossings = 0;
    for (int k = 1; k <= 25000; ++k) {  // 0.5 s
      plant.step(h, hold);
      const Vec6 d = plant.mount().deflection(plant.flange(), plant.tool()) - rest;
      for (int o = 0; o < 6; ++o) {
        if (o != axis) off_axis = std::max(off_axis, std::abs(d[o]));
      }
      if (previous > 0.0 && d[axis] <= 0.0) {  // downward crossing, interpolated
        const double t = h * (k - 1 + previous / (previous - d[axis]));
        if (first < 0.0) first = t;
        last = t;
        ++crossings;
      }
      previous = d[axis];
    }
    ASSERT_GE(crossings, 3);
    const double measured_hz = (crossings - 1) / (last - first);
    EXPECT_NEAR(measured_hz, expected_hz, 1e-4 * expected_hz) << "flange axis " << axis;
    EXPECT_LT(off_axis, 1e-3 * amplitude) << "flange axis " << axis;
  }
}

TEST(CompliantChainPlant, StaticSagIsTheMountsEquilibriumInTheRotatedFlange) {
  // Released undeflected from a held arm, the damped tool settles where CompliantMount puts it
  // under this flange: K δp = R_fᵀ m g in the flange's axes, the tilt balancing the weight's
  // moment.
  const CompliantMountParams p = anisotropic_mount(0.5);
  CompliantChainPlant plant(ur5(1e9), JointFriction{}, p, mount_on_flange());
  const JointVector q = generic_pose();
  plant.reset(q, JointVector::Zero(6));
  const JointVector hold = plant.holding_torque();
  const FlangeMotion flange = plant.flange();
  const Vec3 g = plant.gravity();
  ToolState undeflected;
  undeflected.orientation = Eigen::Quaterniond(flange.rotation);
  undeflected.com_m = flange.position_m + flange.rotation * p.com_m;
  plant.reset(q, JointVector::Zero(6), undeflected);
  for (int k = 0; k < 40000; ++k) plant.step(1e-4, hold);  // 4 s, many time constants
  const ToolState expected = plant.mount().equilibrium(plant.flange(), g);
  EXPECT_LT((plant.tool().com_m - expected.com_m).norm(), 1e-9);
  EXPECT_LT(plant.tool().orientation.angularDistance(expected.orientation), 1e-8);
  const Vec3 sag = plant.mount().deflection(plant.flange(), plant.tool()).head<3>();
  const Vec3 closed_form = (flange.rotation.transpose() * (p.tool_mass_kg * g)).cwiseQuotient(p.stiffness_n_m);
  EXPECT_LT((sag - closed_form).norm(), 1e-6 * closed_form.norm());
  EXPECT_GT((flange.rotation - Mat3::Identity()).norm(), 0.5);  // the flange really is turned
  EXPECT_LT((plant.position() - q).norm(), 1e-9);               // and was held
}

}  // namespace
}  // namespace motion::control
