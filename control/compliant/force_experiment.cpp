#include "control/compliant/force_experiment.hpp"

#include <algorithm>
#include <cmath>

namespace motion::control {

double approach_speed(double desired_force_n, double fraction, double stiffness_n_m, double mass_kg) {
  return fraction * std::abs(desired_force_n) / std::sqrt(stiffness_n_m * mass_kg);
}

ContactPlaneParams table_below(const Vec3& tcp_m, double gap_m, double stiffness_n_m, double damping_ratio,
                               double friction, double tool_mass_kg) {
  ContactPlaneParams table;
  table.point_m = Vec3(0.0, 0.0, tcp_m.z() - gap_m);
  table.normal = Vec3::UnitZ();
  table.stiffness_n_m = stiffness_n_m;
  table.damping_n_s_m = 2.0 * damping_ratio * std::sqrt(stiffness_n_m * tool_mass_kg);
  table.friction_coefficient = friction;
  return table;
}

ForceExperimentResult run_force_experiment(const CompliantScenario& scenario, const ForceExperimentConfig& config) {
  // The table's surface sits `table_gap_m` below the TCP hanging at rest at the start.
  CompliantRobot probe(scenario.robot);
  probe.reset(scenario.start_flange_m, config.seed);
  const ContactPlane plane(table_below(probe.tcp_position(), scenario.table_gap_m, scenario.table_stiffness_n_m,
                                       scenario.table_damping_ratio, scenario.table_friction,
                                       scenario.robot.mount.tool_mass_kg));
  CompliantRobot robot(scenario.robot, &plane);
  robot.reset(scenario.start_flange_m, config.seed);
  return run_force_experiment(robot, config);
}

ForceExperimentResult run_force_experiment(CompliantCell& robot, const ForceExperimentConfig& config) {
  // Tared at rest in free space before the task, from its own readings (the tool's weight).
  const long tare_cycles = std::lround(config.tare_s / robot.period_s());
  Vec6 rest = Vec6::Zero();
  for (long k = 0; k < tare_cycles; ++k) {
    rest += robot.read().displacement;
    robot.hold();
  }
  robot.tare(rest / static_cast<double>(tare_cycles));

  PoseForceLaw law(config.law);
  const RobotReading first = robot.read();
  law.reset(first.arm_m);
  const Vec3 reference = first.arm_m;
  const Vec3 desired(0.0, 0.0, config.desired_force_n);
  const double t_period = robot.period_s();
  const long cycles = std::lround(config.duration_s / t_period);
  const long window = std::lround(config.settle_window_s / t_period);

  ForceExperimentResult out;
  WindowedAcceleration acceleration(config.law.tool.span, t_period);
  acceleration.reset(first.arm_m);
  double peak = 0.0, settle_sum = 0.0;
  PoseForceLawOutput o;
  for (long k = 0; k < cycles; ++k) {
    const RobotReading r = robot.read();
    law.update(r.arm_m, r.displacement, acceleration.update(r.arm_m), reference, desired, o);
    robot.cycle_tcp(o.command_m);
    const double t = static_cast<double>(k) * t_period;
    const double f = r.contact_force_n.z();
    if (r.in_contact && out.contact_time_s < 0.0) out.contact_time_s = t;
    if (out.contact_time_s >= 0.0) peak = std::max(peak, f);
    if (k >= cycles - window) settle_sum += f;
    out.trace.push_back({t, f, o.sensed_force_n.z(), r.arm_m.z(), o.command_m.z()});
  }
  out.mean_force_n = settle_sum / static_cast<double>(window);
  out.settling_error_pct = 100.0 * std::abs(out.mean_force_n - config.desired_force_n) / config.desired_force_n;
  out.overshoot_pct = std::max(0.0, 100.0 * (peak - config.desired_force_n) / config.desired_force_n);
  return out;
}

}  // namespace motion::control
