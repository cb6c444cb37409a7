// The Cartesian impedance law in closed loop with the UR5 (exact model): the target
// second-order system in free space, the series-spring force at contact, the force loop,
// passivity, singular poses, the nullspace, bumpless gain changes, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "chain_fixtures.hpp"
#include "control/analysis/second_order_fit.hpp"
#include "control/kinematics/orientation_error.hpp"
#include "impedance_harness.hpp"
#include "ur5_fixture.hpp"

namespace motion::control {
namespace {

using test::ArmLoop;
using test::table_below;
using test::ur5_down_pose;
using test::ur5_impedance;

const JointVector kRest = JointVector::Zero(6);

Vec3 tool_position(ArmLoop& loop) { return loop.plant().tool_pose().position_m; }

/// Steps x_ref by `step_m` along z in free space and fits a second-order response to z(t).
SecondOrderFit free_step_fit(const ImpedanceConfig& config, double step_m, bool rotors = false) {
  ArmLoop loop(config, 6, {}, ur5_down_pose(), kRest, rotors);
  const double z0 = tool_position(loop).z();
  loop.reference().pose.position_m.z() += step_m;
  std::vector<double> t, y;
  for (int k = 0; k < 1000; ++k) {
    EXPECT_EQ(loop.cycle(), LawStatus::kOk);
    EXPECT_FALSE(loop.law().telemetry().gains_limited);
    t.push_back((k + 1) * loop.period_s());
    y.push_back((tool_position(loop).z() - z0) / step_m);
  }
  return fit_second_order_step(t.data(), y.data(), t.size());
}

TEST(CartesianImpedance, FreeSpaceClosedLoopIsTheTargetSecondOrderSystem) {
  for (double zeta : {0.4, 0.7, 1.3}) {
    SCOPED_TRACE(zeta);
    const ImpedanceConfig config = ur5_impedance(zeta);
    const SecondOrderFit fit = free_step_fit(config, 0.01);
    ASSERT_TRUE(fit.converged);
    const double wn = config.axis[2].natural_frequency_rad_s();
    EXPECT_NEAR(fit.natural_frequency_rad_s, wn, 0.03 * wn);
    EXPECT_NEAR(fit.damping_ratio, zeta, 0.03 * zeta);
    EXPECT_NEAR(fit.gain, 1.0, 1e-3);
    EXPECT_LT(fit.rms_residual, 5e-3);
  }
}

TEST(CartesianImpedance, WithoutASensorTheApparentInertiaIsTheArmsOwn) {
  // The case where inertia shaping should lose: with no measured wrench the law keeps Λ(q),
  // so the same K_d and B_d give √(K/Λ_zz) along z (the mass z meets while the other task
  // axes are held), not the target's √(K/M_d). (Rotor inertia keeps every mode of this arm
  // inside the sampled loop's rule, so no gain is limited.)
  const ImpedanceConfig config = ur5_impedance(0.7, WrenchSource::kUnmeasured);
  ArmLoop probe(config, 6, {}, ur5_down_pose(), kRest, true);
  JointMatrix m;
  TaskJacobian j;
  probe.model().mass_matrix(ur5_down_pose(), m);
  probe.kinematics().jacobian(ur5_down_pose(), j);
  const TaskMatrix lambda = (j * m.inverse() * j.transpose()).inverse();
  const SecondOrderFit fit = free_step_fit(config, 0.01, true);
  ASSERT_TRUE(fit.converged);
  const double target = config.axis[2].natural_frequency_rad_s();
  const double arm = std::sqrt(config.axis[2].stiffness / lambda(2, 2));
  ASSERT_GT(std::abs(arm - target), 0.2 * target);  // a pose where the difference shows
  EXPECT_GT(std::abs(fit.natural_frequency_rad_s - target), 0.1 * target);
  EXPECT_NEAR(fit.natural_frequency_rad_s, arm, 0.05 * arm);
}

/// Settles the tool on a table with x_ref `depth_m` below its surface (ramped down over 0.5 s)
/// and returns the mean contact force along z over the last 0.2 s of `seconds`.
double settled_contact_force(ArmLoop& loop, double surface_z, double depth_m, double seconds) {
  const double z_start = loop.reference().pose.position_m.z();
  const double z_goal = surface_z - depth_m;
  double sum = 0.0;
  int samples = 0;
  const int cycles = static_cast<int>(seconds / loop.period_s());
  for (int k = 0; k < cycles; ++k) {
    const double s = std::min(1.0, k * loop.period_s() / 0.5);
    loop.reference().pose.position_m.z() = z_start + (z_goal - z_start) * s * s * (3.0 - 2.0 * s);
    EXPECT_NE(loop.cycle(), LawStatus::kNonFinite);
    if (k >= cycles - 200) {
      sum += loop.plant().contact().force_n.z();
      ++samples;
    }
  }
  return sum / samples;
}

TEST(CartesianImpedance, SteadyContactForceIsTheSeriesSpringForce) {
  for (WrenchSource source : {WrenchSource::kMeasured, WrenchSource::kUnmeasured}) {
    for (double k_env : {5e3, 2e4}) {
      SCOPED_TRACE(k_env);
      const ImpedanceConfig config = ur5_impedance(0.7, source);
      const bool rotors = source == WrenchSource::kUnmeasured;  // no gain limited
      ArmLoop probe(config, 6, {}, ur5_down_pose(), kRest, rotors);
      const Vec3 tool = tool_position(probe);
      const ContactPlaneParams table = table_below(tool, 0.003, k_env);
      ArmLoop loop(config, 6, {table}, ur5_down_pose(), kRest, rotors);
      const double depth = 0.006;
      const double k_d = config.axis[2].stiffness;
      const double expected = k_d * k_env * depth / (k_d + k_env);
      EXPECT_NEAR(settled_contact_force(loop, table.point_m.z(), depth, 1.5), expected, 2e-3 * expected);
    }
  }
}

TEST(CartesianImpedance, ForceLoopReachesItsTargetWithoutOvershoot) {
  ImpedanceConfig config = ur5_impedance(0.7);
  config.force_bandwidth_rad_s = 5.0;  // ωn/5.2: the fastest the rule allows
  ArmLoop probe(config, 6, {}, ur5_down_pose(), kRest);
  const Vec3 tool = tool_position(probe);
  // From free space 2 mm above the table (the loop approaches at its rate bound), and from a
  // light contact.
  for (double gap : {0.002, -0.001}) {
    SCOPED_TRACE(gap);
    const ContactPlaneParams table = table_below(tool, gap);
    ArmLoop loop(config, 6, {table}, ur5_down_pose(), kRest);
    for (int k = 0; k < 500; ++k) loop.cycle();
    const double f0 = loop.plant().contact().force_n.z();
    const double target = 20.0;
    const ForceTargetResult accepted = loop.law().set_force_target(2, target, loop.state().position);
    ASSERT_EQ(accepted.status, ImpedanceCheck::kOk);
    double peak = f0;
    double last_mean = 0.0;
    const int cycles = 2000;
    for (int k = 0; k < cycles; ++k) {
      ASSERT_NE(loop.cycle(), LawStatus::kNonFinite);
      const double f = loop.plant().contact().force_n.z();
      peak = std::max(peak, f);
      if (k >= cycles - 200) last_mean += f / 200.0;
    }
    EXPECT_LE(peak - target, 0.2 * (target - f0)) << "peak " << peak << " from " << f0;
    EXPECT_NEAR(last_mean, target, 0.01 * target);
    EXPECT_NEAR(loop.law().telemetry().force_target_n[2], target, 0.0);
  }
}

double impedance_energy(ArmLoop& loop, const ImpedanceConfig& config, WrenchSource source) {
  const ImpedanceTelemetry& t = loop.law().telemetry();
  TaskPose pose;
  TaskJacobian j;
  loop.kinematics().forward(loop.plant().position(), pose);
  loop.kinematics().jacobian(loop.plant().position(), j);
  TaskVector error(6), twist = j * loop.plant().velocity();
  error.head<3>() = pose.position_m - loop.reference().pose.position_m;
  error.tail<3>() = orientation_error(pose.rotation, loop.reference().pose.rotation);
  double v = 0.0;
  for (Eigen::Index i = 0; i < 6; ++i) v += 0.5 * t.stiffness[i] * error[i] * error[i];
  if (source == WrenchSource::kMeasured) {
    for (Eigen::Index i = 0; i < 6; ++i) v += 0.5 * config.axis[i].inertia * twist[i] * twist[i];
  } else {
    JointMatrix m;
    loop.model().mass_matrix(loop.plant().position(), m);
    v += 0.5 * loop.plant().velocity().dot(m * loop.plant().velocity());
  }
  return v;
}

TEST(CartesianImpedance, ImpedanceEnergyNeverGrowsInFreeSpaceWithAFixedReference) {
  std::mt19937_64 rng(17);
  for (WrenchSource source : {WrenchSource::kMeasured, WrenchSource::kUnmeasured}) {
    for (int trial = 0; trial < 2; ++trial) {
      SCOPED_TRACE(trial);
      const ImpedanceConfig config = ur5_impedance(0.3, source);  // lightly damped: the hard case
      // Without a sensor, rotor inertia keeps every mode inside the sampled loop's rule, so K_d
      // is constant (a pose-dependent limit would change V by itself).
      const JointVector qd0 = test::random_vector(rng, 6, 0.3);
      ArmLoop loop(config, 6, {}, ur5_down_pose(), qd0, source == WrenchSource::kUnmeasured);
      loop.reference().pose.position_m += Vec3(0.01, -0.02, 0.015);
      loop.reference().pose.rotation = Eigen::AngleAxisd(0.05, Vec3(1, 1, 0).normalized()) * loop.reference().pose.rotation;
      loop.cycle();
      double previous = impedance_energy(loop, config, source);
      const double start = previous;
      double worst_rise = 0.0;
      for (int k = 0; k < 1500; ++k) {
        loop.cycle();
        ASSERT_FALSE(loop.law().telemetry().gains_limited);
        const double v = impedance_energy(loop, config, source);
        worst_rise = std::max(worst_rise, v - previous);
        previous = v;
      }
      // Sampling leaves a rise of the order of the round-off of V, nothing that accumulates.
      EXPECT_LE(worst_rise, 1e-9 * start) << "start " << start;
      EXPECT_LT(previous, 0.25 * start);  // and the damping does take it
    }
  }
}

TEST(CartesianImpedance, WithoutASensorTheGainsAreHeldToWhatTheArmsOwnInertiaAllows) {
  // Without rotor inertia the wrist roll has 1.3e-4 kg m² about the tool axis: B = 2.2 N m s/rad
  // would decay at 17 000 1/s, β·T = 17, and the sampled loop diverges. The law softens the
  // modes beyond the rule and stays stable.
  ArmLoop loop(ur5_impedance(0.7, WrenchSource::kUnmeasured), 6, {}, ur5_down_pose(), kRest);
  loop.reference().pose.rotation = Eigen::AngleAxisd(0.1, Vec3::UnitZ()) * loop.reference().pose.rotation;
  loop.reference().pose.position_m.z() += 0.01;
  for (int k = 0; k < 2000; ++k) ASSERT_NE(loop.cycle(), LawStatus::kNonFinite);
  const ImpedanceTelemetry& t = loop.law().telemetry();
  EXPECT_TRUE(t.gains_limited);
  EXPECT_LT(t.stiffness[5], 0.1 * 50.0);
  EXPECT_LT(t.error.norm(), 1e-3);  // settled, not diverged
}

TEST(CartesianImpedance, TorquesStayWithinLimitsNearTheElbowSingularity) {
  // The reference pulls the tool 3 cm outwards past full stretch: the arm runs into (and
  // through) the elbow singularity. Singularity damping keeps the torque within the limits
  // without clipping; the undamped law (the case that should lose) has to clip.
  for (double max_mass : {100.0, std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(max_mass);
    ImpedanceConfig config = ur5_impedance(0.7);
    for (Eigen::Index i = 0; i < 3; ++i) config.axis[i] = {3.0, 2.0 * 0.7 * std::sqrt(500.0 * 3.0), 500.0};
    config.force_bandwidth_rad_s = 0.5;
    config.max_apparent_mass_kg = max_mass;
    JointVector q0(6);
    q0 << 0.0, -0.6, 0.35, -1.2, -1.5708, 0.0;  // elbow nearly straight
    ArmLoop loop(config, 6, {}, q0, kRest);
    const Vec3 outward = Vec3(tool_position(loop).x(), tool_position(loop).y(), 0.0).normalized();
    loop.reference().pose.position_m += 0.03 * outward;
    int clipped = 0;
    double nearest = 1.0;
    double worst_ratio = 0.0;
    for (int k = 0; k < 1000; ++k) {
      const LawStatus s = loop.cycle();
      ASSERT_NE(s, LawStatus::kNonFinite);
      clipped += s == LawStatus::kSaturated;
      nearest = std::min(nearest, loop.kinematics().singularity(loop.state().position).inverse_condition);
      for (Eigen::Index i = 0; i < 6; ++i) {
        worst_ratio = std::max(worst_ratio, std::abs(loop.torque()[i]) / config.torque_limit_nm[i]);
      }
    }
    EXPECT_LE(worst_ratio, 1.0);  // the clip holds in both cases
    EXPECT_LT(nearest, 0.01);     // it did get to the singularity (0.17 at the working pose)
    if (std::isfinite(max_mass)) {
      EXPECT_EQ(clipped, 0);
      EXPECT_LT(worst_ratio, 0.8);
    } else {
      EXPECT_GT(clipped, 0);
    }
  }
}

TEST(CartesianImpedance, NullspacePostureDoesNotAccelerateTheTool) {
  // A position-only task leaves the UR5 three joint directions; the posture acts only there.
  ImpedanceConfig config = ur5_impedance(0.7);
  config.posture_frequency_rad_s = 6.0;
  ArmLoop loop(config, 3, {}, ur5_down_pose(), kRest);
  std::mt19937_64 rng(23);
  JointState state;
  state.position = ur5_down_pose() + test::random_vector(rng, 6, 0.05);
  state.velocity = test::random_vector(rng, 6, 0.2);
  TaskVector wrench = TaskVector::Zero(3);
  JointVector tau_a, tau_b, acc;
  loop.law().set_posture(ur5_down_pose());
  loop.law().update(loop.reference(), wrench, state, 1e-3, tau_a);
  loop.law().set_posture(ur5_down_pose() + test::random_vector(rng, 6, 0.5));
  loop.law().update(loop.reference(), wrench, state, 1e-3, tau_b);
  ASSERT_GT((tau_b - tau_a).norm(), 1e-3);
  JointMatrix m;
  TaskJacobian j;
  loop.model().mass_matrix(state.position, m);
  loop.kinematics().jacobian(state.position, j);
  acc = m.llt().solve(tau_b - tau_a);
  EXPECT_LT((j * acc).norm(), 1e-9 * (1.0 + acc.norm()));

  // Closed loop: the posture moves the joints, the tool stays on its reference.
  JointVector posture = ur5_down_pose();
  posture[3] += 0.3;
  posture[5] += 0.4;
  loop.law().reset(loop.state());
  loop.law().set_posture(posture);
  const double posture_error0 = (posture - ur5_down_pose()).norm();
  double worst_tool_error = 0.0;
  for (int k = 0; k < 1500; ++k) {
    loop.cycle();
    worst_tool_error = std::max(worst_tool_error, (tool_position(loop) - loop.reference().pose.position_m).norm());
  }
  // Only the part of the posture error the task leaves free can go; the joints move there.
  EXPECT_LT((posture - loop.plant().position()).norm(), 0.8 * posture_error0);
  EXPECT_GT((loop.plant().position() - ur5_down_pose()).norm(), 0.1);
  EXPECT_LT(worst_tool_error, 1e-4);
}

TEST(CartesianImpedance, StiffnessChangeInContactIsBumplessAndSettlesToTheNewSpring) {
  const ImpedanceConfig config = ur5_impedance(0.7);
  ArmLoop probe(config, 6, {}, ur5_down_pose(), kRest);
  const ContactPlaneParams table = table_below(tool_position(probe), 0.002);
  ArmLoop loop(config, 6, {table}, ur5_down_pose(), kRest);
  const double depth = 0.008;
  settled_contact_force(loop, table.point_m.z(), depth, 1.5);
  const double k_new = 4000.0;
  const double b_new = 2.0 * 0.7 * std::sqrt(k_new * config.axis[2].inertia);
  // The jump an immediate change would make: Jᵀ ΔK x̃ on the z axis.
  TaskJacobian j;
  loop.kinematics().jacobian(loop.plant().position(), j);
  const double error_z = loop.law().telemetry().error[2];
  const double jump = (j.row(2).transpose() * (k_new - config.axis[2].stiffness) * error_z).norm();
  ASSERT_EQ(loop.law().set_axis_gains(2, k_new, b_new), ImpedanceCheck::kOk);
  JointVector previous = loop.torque();
  double worst_step = 0.0;
  for (int k = 0; k < 400; ++k) {
    loop.cycle();
    worst_step = std::max(worst_step, (loop.torque() - previous).norm());
    previous = loop.torque();
  }
  EXPECT_LT(worst_step, 0.05 * jump) << "jump " << jump;
  EXPECT_DOUBLE_EQ(loop.law().telemetry().stiffness[2], k_new);
  const double expected = k_new * table.stiffness_n_m * depth / (k_new + table.stiffness_n_m);
  EXPECT_NEAR(settled_contact_force(loop, table.point_m.z(), depth, 1.0), expected, 2e-3 * expected);
}

TEST(CartesianImpedance, GainAndForceCommandsAreCheckedAndRefusedWithTheReason) {
  const ImpedanceConfig config = ur5_impedance(0.7);
  ArmLoop loop(config, 6, {}, ur5_down_pose(), kRest);
  CartesianImpedance& law = loop.law();
  EXPECT_EQ(law.set_axis_gains(2, -5.0, 10.0), ImpedanceCheck::kNonPositive);
  EXPECT_EQ(law.set_axis_gains(2, std::numeric_limits<double>::quiet_NaN(), 10.0), ImpedanceCheck::kNonFinite);
  EXPECT_EQ(law.set_axis_gains(2, 1e5, 10.0), ImpedanceCheck::kTooFastForPeriod);  // √(K/M)·T = 0.18
  EXPECT_EQ(law.set_axis_gains(2, 2000.0, 400.0), ImpedanceCheck::kTooFastForPeriod);  // B/M·T = 0.13
  EXPECT_EQ(law.set_axis_gains(7, 2000.0, 100.0), ImpedanceCheck::kBadAxis);
  EXPECT_EQ(law.set_axis_gains(2, 30.0, 10.0), ImpedanceCheck::kForceLoopTooFast);
  loop.cycle();
  EXPECT_EQ(law.telemetry().stiffness[2], config.axis[2].stiffness);  // nothing changed

  const JointVector q = ur5_down_pose();
  EXPECT_EQ(law.set_force_target(3, 1.0, q).status, ImpedanceCheck::kRotationAxis);
  EXPECT_EQ(law.set_force_target(-1, 1.0, q).status, ImpedanceCheck::kBadAxis);
  const ForceTargetResult far = law.set_force_target(2, 5000.0, q);
  EXPECT_EQ(far.status, ImpedanceCheck::kBeyondTorqueLimits);
  ASSERT_GE(far.joint, 0);
  EXPECT_GT(std::abs(far.needed_nm), far.limit_nm);
  EXPECT_EQ(far.limit_nm, config.torque_limit_nm[far.joint]);
  EXPECT_EQ(law.set_force_target(2, 20.0, q).status, ImpedanceCheck::kOk);

  ArmLoop blind(ur5_impedance(0.7, WrenchSource::kUnmeasured), 6, {}, ur5_down_pose(), kRest);
  EXPECT_EQ(blind.law().set_force_target(2, 20.0, q).status, ImpedanceCheck::kNoSensor);
}

TEST(CartesianImpedance, BadConfigurationIsRefusedNamingTheAxisAndTheRule) {
  const auto refuses = [](const ImpedanceConfig& c, const char* what) {
    ArmLoop probe(ur5_impedance(), 6, {}, ur5_down_pose(), kRest);
    try {
      CartesianImpedance law(probe.kinematics(), probe.model(), c);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  ImpedanceConfig c = ur5_impedance();
  c.axis[1].inertia = 0.0;
  refuses(c, "axis y");
  c = ur5_impedance();
  c.axis[4].damping = std::numeric_limits<double>::quiet_NaN();
  refuses(c, "axis ry");
  c = ur5_impedance();
  c.axis[2].stiffness = 1e6;  // √(K/M) T = 0.58
  refuses(c, "rho*T");
  c = ur5_impedance();
  c.period_s = 0.01;  // the same gains, ten times slower: B/M T = 0.36
  refuses(c, "rho*T");
  c = ur5_impedance();
  c.force_bandwidth_rad_s = 10.0;
  refuses(c, "force_bandwidth_rad_s");
  c = ur5_impedance();
  c.torque_limit_nm.resize(5);
  refuses(c, "torque_limit_nm");
}

TEST(CartesianImpedance, NonFiniteInputGivesZeroTorqueAndAStatus) {
  ArmLoop loop(ur5_impedance(), 6, {}, ur5_down_pose(), kRest);
  JointState state = loop.state();
  TaskVector wrench = TaskVector::Zero(6);
  JointVector tau;
  wrench[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(loop.law().update(loop.reference(), wrench, state, 1e-3, tau), LawStatus::kNonFinite);
  EXPECT_EQ(tau, JointVector::Zero(6));
  wrench.setZero();
  state.velocity[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(loop.law().update(loop.reference(), wrench, state, 1e-3, tau), LawStatus::kNonFinite);
}

TEST(CartesianImpedance, JointFormEqualsTheTaskFormOnTheForwardKinematicsOfItsReference) {
  ArmLoop loop(ur5_impedance(), 6, {}, ur5_down_pose(), kRest);
  std::mt19937_64 rng(29);
  JointReference joint_ref;
  joint_ref.position = ur5_down_pose() + test::random_vector(rng, 6, 0.05);
  joint_ref.velocity = test::random_vector(rng, 6, 0.3);
  joint_ref.acceleration = test::random_vector(rng, 6, 1.0);
  JointState state;
  state.position = ur5_down_pose();
  state.velocity = test::random_vector(rng, 6, 0.3);
  TaskVector wrench = TaskVector::Zero(6);
  wrench[2] = 4.0;

  TaskReference task_ref;
  task_ref.resize(6);
  TaskJacobian j;
  TaskVector jdq;
  loop.kinematics().forward(joint_ref.position, task_ref.pose);
  loop.kinematics().jacobian(joint_ref.position, j);
  loop.kinematics().jacobian_dot_times_qdot(joint_ref.position, joint_ref.velocity, jdq);
  task_ref.velocity = j * joint_ref.velocity;
  task_ref.acceleration = j * joint_ref.acceleration + jdq;

  JointVector tau_joint, tau_task;
  loop.law().set_measured_wrench(wrench);
  ASSERT_EQ(loop.law().update(joint_ref, state, 1e-3, tau_joint), LawStatus::kOk);
  loop.law().reset(state);
  loop.law().set_posture(joint_ref.position);
  ASSERT_EQ(loop.law().update(task_ref, wrench, state, 1e-3, tau_task), LawStatus::kOk);
  EXPECT_LT((tau_joint - tau_task).norm(), 1e-9);
}

}  // namespace
}  // namespace motion::control
