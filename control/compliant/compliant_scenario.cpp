#include "control/compliant/compliant_scenario.hpp"

#include <algorithm>
#include <cmath>

#include "control/trajectory/quintic.hpp"

namespace motion::control {

CompliantScenario default_scenario() {
  CompliantScenario s;
  GantryParams& g = s.robot.gantry;
  g.moving_mass_kg = Vec3(60.0, 35.0, 20.0);
  for (int i = 0; i < 3; ++i) {
    g.friction.joint[i].coulomb_nm = 5.0;     // N
    g.friction.joint[i].viscous_nm_s = 40.0;  // N s/m
    g.friction.joint[i].smoothing_rad_s = 1e-3;  // m/s
  }
  CompliantMountParams& m = s.robot.mount;
  m.tool_mass_kg = 4.0;
  m.com_m = Vec3(0.05, 0.0, -0.06);
  m.inertia_kgm2 = Eigen::Vector3d(0.012, 0.015, 0.010).asDiagonal();
  m.tcp_m = Vec3(0.0, 0.0, -0.15);
  m.stiffness_n_m = Vec3::Constant(4.0e4);
  m.rotational_stiffness_nm_rad = Vec3::Constant(150.0);
  // About 3 % of critical damping on each direction: a poorly damped mount.
  const double zeta = 0.03;
  m.damping_n_s_m = Vec3::Constant(2.0 * zeta * std::sqrt(4.0e4 * m.tool_mass_kg));
  const double tilt_inertia = 0.015 + m.tool_mass_kg * m.com_m.squaredNorm();
  m.rotational_damping_nm_s_rad = Vec3::Constant(2.0 * zeta * std::sqrt(150.0 * tilt_inertia));

  ServoParams& v = s.robot.servo;
  v.interface_period_s = 0.004;
  v.ticks_per_interface = 4;
  v.delay_cycles = 3;
  v.position_gain_1_s = 50.0;
  v.velocity_bandwidth_rad_s = 400.0;
  v.velocity_integral_rad_s = 100.0;
  // The drive's tuning counts the moving mass and the tool it carries.
  v.axis_mass_kg = Vec3(64.0, 39.0, 24.0);
  v.force_limit_n = JointVector::Constant(3, 3000.0);

  s.robot.sensor.resolution_m = 1e-6;
  s.robot.sensor.noise_m = 1e-6;
  s.robot.sensor.resolution_rad = 1e-5;
  s.robot.sensor.noise_rad = 1e-5;
  s.robot.substeps = 4;
  return s;
}

Vec3 start_tcp(const CompliantScenario& s) { return s.start_flange_m + s.robot.mount.tcp_m; }

Eigen::MatrixXd sample_path(const Vec3& start_m, const std::vector<PathLeg>& legs, double rest_before_s,
                            double rest_after_s, double period_s) {
  std::vector<Vec3> samples;
  auto hold = [&](const Vec3& p, double seconds) {
    const long n = std::lround(seconds / period_s);
    for (long k = 0; k < n; ++k) samples.push_back(p);
  };
  hold(start_m, rest_before_s);
  Vec3 here = start_m;
  for (const PathLeg& leg : legs) {
    QuinticTrajectory q;
    q.plan(JointVector(here), JointVector(leg.goal_m), leg.duration_s);
    const long n = std::lround(leg.duration_s / period_s);
    JointReference r;
    for (long k = 1; k <= n; ++k) {
      q.sample(static_cast<double>(k) * period_s, r);
      samples.push_back(r.position.head<3>());
    }
    here = leg.goal_m;
    hold(here, leg.dwell_s);
  }
  hold(here, rest_after_s);
  Eigen::MatrixXd out(3, static_cast<Eigen::Index>(samples.size()));
  for (std::size_t k = 0; k < samples.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = samples[k];
  return out;
}

Eigen::MatrixXd sample_chirp(const Eigen::VectorXd& centre_m, double f0_hz, double f1_hz, double duration_s, double amplitude_m,
                             double acceleration_m_s2, double period_s, double rest_s) {
  const long per_axis = std::lround(duration_s / period_s);
  const long rest = std::lround(rest_s / period_s);
  const int axes = static_cast<int>(centre_m.size());
  const long total = rest + axes * (per_axis + rest);
  Eigen::MatrixXd out = centre_m.replicate(1, total);
  const double rate = std::log(f1_hz / f0_hz) / duration_s;
  for (int axis = 0; axis < axes; ++axis) {
    const long first = rest + axis * (per_axis + rest);
    for (long k = 0; k < per_axis; ++k) {
      const double t = static_cast<double>(k) * period_s;
      const double f = f0_hz * std::exp(rate * t);
      const double phase = 2.0 * M_PI * f0_hz * (std::exp(rate * t) - 1.0) / rate;
      const double w = 2.0 * M_PI * f;
      const double fade_s = 0.1 * duration_s;
      const double fade = std::min({1.0, t / fade_s, (duration_s - t) / fade_s});
      const double a = std::min(amplitude_m, acceleration_m_s2 / (w * w)) * std::max(0.0, fade);
      out(axis, first + k) += a * std::sin(phase);
    }
  }
  return out;
}

Eigen::MatrixXd back_and_forth_z(const Vec3& p0, double period_s) {
  return sample_path(p0, {{p0 + Vec3(0.0, 0.0, 0.2), 0.4, 0.3}, {p0, 0.4, 0.0}}, 0.2, 0.8, period_s);
}

Eigen::MatrixXd back_and_forth_z_slow(const Vec3& p0, double period_s) {
  return sample_path(p0, {{p0 + Vec3(0.0, 0.0, 0.12), 0.5, 0.25}, {p0, 0.5, 0.0}}, 0.2, 0.6, period_s);
}

Eigen::MatrixXd axis_by_axis(const Vec3& p0, double period_s) {
  std::vector<PathLeg> legs;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 out = p0;
    out[axis] += 0.15;
    legs.push_back({out, 0.45, 0.25});
    legs.push_back({p0, 0.45, 0.35});
  }
  return sample_path(p0, legs, 0.2, 0.5, period_s);
}

Eigen::MatrixXd unseen_path(const Vec3& p0, double period_s) {
  return sample_path(p0,
                     {{p0 + Vec3(0.12, 0.0, 0.15), 0.45, 0.25}, {p0 + Vec3(0.12, -0.1, 0.05), 0.35, 0.3}, {p0, 0.5, 0.0}},
                     0.2, 0.8, period_s);
}

Eigen::MatrixXd back_and_forth_z(const CompliantScenario& s) {
  return back_and_forth_z(start_tcp(s), s.robot.servo.interface_period_s);
}

Eigen::MatrixXd back_and_forth_z_slow(const CompliantScenario& s) {
  return back_and_forth_z_slow(start_tcp(s), s.robot.servo.interface_period_s);
}

Eigen::MatrixXd axis_by_axis(const CompliantScenario& s) { return axis_by_axis(start_tcp(s), s.robot.servo.interface_period_s); }

Eigen::MatrixXd unseen_path(const CompliantScenario& s) { return unseen_path(start_tcp(s), s.robot.servo.interface_period_s); }

Eigen::MatrixXd CellRun::measured_tcp() const {
  Eigen::MatrixXd out(3, static_cast<Eigen::Index>(readings.size()));
  for (std::size_t k = 0; k < readings.size(); ++k) {
    out.col(static_cast<Eigen::Index>(k)) = readings[k].arm_m + readings[k].displacement.head<3>();
  }
  return out;
}

Eigen::MatrixXd CellRun::arm() const {
  Eigen::MatrixXd out(3, static_cast<Eigen::Index>(readings.size()));
  for (std::size_t k = 0; k < readings.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = readings[k].arm_m;
  return out;
}

Eigen::MatrixXd CellRun::true_tcp() const {
  Eigen::MatrixXd out(3, static_cast<Eigen::Index>(readings.size()));
  for (std::size_t k = 0; k < readings.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = readings[k].true_tcp_m;
  return out;
}

Eigen::MatrixXd CellRun::displacement() const {
  Eigen::MatrixXd out(6, static_cast<Eigen::Index>(readings.size()));
  for (std::size_t k = 0; k < readings.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = readings[k].displacement;
  return out;
}

Eigen::MatrixXd CellRun::true_displacement() const {
  Eigen::MatrixXd out(6, static_cast<Eigen::Index>(readings.size()));
  for (std::size_t k = 0; k < readings.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = readings[k].true_displacement;
  return out;
}

Eigen::MatrixXd CellRun::joints() const {
  const Eigen::Index axes = readings.empty() ? 0 : readings.front().joints.size();
  Eigen::MatrixXd out(axes, static_cast<Eigen::Index>(readings.size()));
  for (std::size_t k = 0; k < readings.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = readings[k].joints;
  return out;
}

CellRun run_commands(CompliantCell& robot, const JointVector& start, const Eigen::MatrixXd& axis_commands,
                     std::uint64_t seed) {
  CellRun run;
  const Eigen::Index n = axis_commands.cols();
  robot.reset(start, seed);
  run.readings.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    run.readings.push_back(robot.read());
    robot.cycle(axis_commands.col(k));
  }
  return run;
}

}  // namespace motion::control
