// The pose-based force law: its fixed point in closed form against a quasi-static contact
// (f_d with the contact-scaled displacement, C_t/C_s f_d with eq. 2 as printed), its rate
// limit, its refusal of non-finite input, and f_d held on the simulated cell.
#include <gtest/gtest.h>

#include <cmath>

#include "control/compliant/compliant_scenario.hpp"
#include "control/compliant/force_experiment.hpp"
#include "control/compliant/pose_force_law.hpp"

namespace motion::control {
namespace {

/// An ideal position level (x_a(k+1) = x_d(k)) pressing a tool on springs C_s against an object
/// of compliance C_env whose surface is at z = 0 (the table below): the force on the tool is
/// f = −x_a / C_t for x_a < 0, the sensor shows s = C_s f.
double settle(ContactDisplacement form, double cs, double cenv, double believed_cs, double believed_cenv) {
  PoseForceLawConfig c;
  c.sensor_compliance_m_n = Vec3::Constant(believed_cs);
  c.environment_compliance_m_n = Vec3::Constant(believed_cenv);
  c.max_speed_m_s = 1.0;
  c.form = form;
  PoseForceLaw law(c);
  Vec3 arm(0.0, 0.0, 1e-4);
  law.reset(arm);
  PoseForceLawOutput out;
  double f = 0.0;
  for (int k = 0; k < 400; ++k) {
    f = arm.z() < 0.0 ? -arm.z() / (cs + cenv) : 0.0;
    Vec6 s = Vec6::Zero();
    s[2] = cs * f;
    EXPECT_TRUE(law.update(arm, s, Vec3::Zero(), arm, Vec3(0.0, 0.0, 40.0), out));
    arm = out.command_m;
  }
  return f;
}

TEST(PoseForceLaw, TotalFormSettlesAtTheDesiredForceOnACompliantObject) {
  const double cs = 2.5e-5, cenv = 5e-6;
  EXPECT_NEAR(settle(ContactDisplacement::kTotal, cs, cenv, cs, cenv), 40.0, 1e-9);
  // A wrong belief about the object only changes how fast it gets there.
  EXPECT_NEAR(settle(ContactDisplacement::kTotal, cs, cenv, cs, 1.5 * cenv), 40.0, 1e-9);
  // A miscalibrated sensor scales the force: f = Ĉ_s / C_s · f_d.
  EXPECT_NEAR(settle(ContactDisplacement::kTotal, cs, cenv, 1.01 * cs, cenv), 40.0 * 1.01, 1e-9);
}

TEST(PoseForceLaw, PrintedFormSettlesAtTotalOverSensorCompliance) {
  const double cs = 2.5e-5, cenv = 5e-6;
  EXPECT_NEAR(settle(ContactDisplacement::kSensor, cs, cenv, cs, cenv), 40.0 * (cs + cenv) / cs, 1e-9);
  // On a rigid object both forms agree.
  EXPECT_NEAR(settle(ContactDisplacement::kSensor, cs, 0.0, cs, 0.0), 40.0, 1e-9);
}

TEST(PoseForceLaw, LimitsTheCommandRateAndHoldsOnNonFiniteInput) {
  PoseForceLawConfig c;
  c.max_speed_m_s = 0.005;
  c.period_s = 0.004;
  PoseForceLaw law(c);
  law.reset(Vec3::Zero());
  PoseForceLawOutput out;
  // In free space the wanted pose is C_t f_d below the arm: the command walks there at the limit.
  ASSERT_TRUE(law.update(Vec3::Zero(), Vec6::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 40.0), out));
  EXPECT_NEAR(out.command_m.z(), -c.max_speed_m_s * c.period_s, 1e-15);
  const Vec3 held = out.command_m;
  Vec6 bad = Vec6::Zero();
  bad[2] = std::nan("");
  EXPECT_FALSE(law.update(Vec3::Zero(), bad, Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 40.0), out));
  EXPECT_EQ(out.command_m, held);
}

TEST(PoseForceLaw, RejectsInvalidConfiguration) {
  PoseForceLawConfig c;
  c.sensor_compliance_m_n.x() = 0.0;
  EXPECT_THROW(PoseForceLaw{c}, std::invalid_argument);
  c = PoseForceLawConfig{};
  c.max_speed_m_s = -1.0;
  EXPECT_THROW(PoseForceLaw{c}, std::invalid_argument);
}

TEST(PoseForceLaw, HoldsTheDesiredForceOnTheSimulatedCell) {
  // The whole cell: servo delay and lag, the tool on its mount, the stiff table. The controller
  // knows the sensor compliance exactly and the table's within 50 %: steady at f_d.
  const CompliantScenario s = default_scenario();
  ForceExperimentConfig fc;
  fc.law.period_s = s.robot.servo.interface_period_s;
  fc.law.sensor_compliance_m_n = s.robot.mount.stiffness_n_m.cwiseInverse();
  fc.law.environment_compliance_m_n = Vec3::Constant(1.5 / s.table_stiffness_n_m);
  fc.law.max_speed_m_s = approach_speed(fc.desired_force_n, 0.2, s.table_stiffness_n_m / 1.5, s.robot.mount.tool_mass_kg);
  const ForceExperimentResult r = run_force_experiment(s, fc);
  ASSERT_GE(r.contact_time_s, 0.0);
  // What is left: the sensor's noise averaged over the window, and the weight's tare.
  EXPECT_LT(r.settling_error_pct, 0.5);
}

}  // namespace
}  // namespace motion::control
