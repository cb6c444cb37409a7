#include "control/compliant/compliant_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <functional>
#include <memory>

#include "control/compliant/learning_loop.hpp"
#include "control/compliant/model_fit.hpp"
#include "control/compliant/model_validation.hpp"
#include "control/compliant/robot_model_choice.hpp"
#include "control/compliant/study_carrier.hpp"

namespace motion::control {

namespace {

__attribute__((format(printf, 1, 2))) std::string format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

Eigen::MatrixXd shifted(const Eigen::MatrixXd& x, const Eigen::VectorXd& by) { return x.colwise() + by; }

PathTrace trace_of(const CellRun& run, const Eigen::MatrixXd& target, double period_s) {
  PathTrace t;
  t.t_s = Eigen::VectorXd::LinSpaced(target.cols(), 0.0, period_s * static_cast<double>(target.cols() - 1));
  t.target_m = target;
  t.displacement = run.true_displacement();
  t.error_m = run.true_tcp() - target;
  return t;
}

/// The error left after the path's last move: over its final `seconds` of rest.
double tail_rms(const Eigen::MatrixXd& error, double seconds, double period_s) {
  const Eigen::Index n = std::min<Eigen::Index>(error.cols(), std::lround(seconds / period_s));
  return rms_norm(error.rightCols(n));
}

}  // namespace

double rms_norm(const Eigen::MatrixXd& error) {
  return error.cols() == 0 ? 0.0 : std::sqrt(error.colwise().squaredNorm().sum() / static_cast<double>(error.cols()));
}

double max_norm(const Eigen::MatrixXd& error) { return error.cols() == 0 ? 0.0 : error.colwise().norm().maxCoeff(); }

StudyResult run_compliant_study(const StudyOptions& opt) {
  CompliantScenario sc = default_scenario();
  sc.robot.servo.command_filter_s = opt.interface_filter_s;
  CompliantRobot robot(sc.robot);
  const Vec3 offset = sc.robot.mount.tcp_m;
  StudyCarrier c;
  c.robot = &robot;
  c.q0 = sc.start_flange_m;
  c.tcp0 = start_tcp(sc);
  {
    const CompliantMountParams& m = sc.robot.mount;
    const ServoParams& v = sc.robot.servo;
    c.description = format(
        "cell: Cartesian gantry (%.0f/%.0f/%.0f kg), servo P(%.0f 1/s)-PI at %.0f Hz behind a %.0f Hz interface, %d cycles "
        "of delay; %.1f kg tool on a 6-D mount (%.3g N/m, %.3g N m/rad, %.1f %% damping), CoM (%.0f, %.0f, %.0f) mm from "
        "the compliance centre; sensor noise %.3g um / %.3g urad",
        sc.robot.gantry.moving_mass_kg.x(), sc.robot.gantry.moving_mass_kg.y(), sc.robot.gantry.moving_mass_kg.z(),
        v.position_gain_1_s, v.ticks_per_interface / v.interface_period_s, 1.0 / v.interface_period_s, v.delay_cycles,
        m.tool_mass_kg, m.stiffness_n_m.z(), m.rotational_stiffness_nm_rad.y(),
        100.0 * m.damping_n_s_m.z() / (2.0 * std::sqrt(m.stiffness_n_m.z() * m.tool_mass_kg)), 1e3 * m.com_m.x(),
        1e3 * m.com_m.y(), 1e3 * m.com_m.z(), 1e6 * sc.robot.sensor.noise_m, 1e6 * sc.robot.sensor.noise_rad);
  }
  c.robot_name = kCompliantGantryRobot;
  c.axis_names = {"x", "y", "z"};
  c.mount = sc.robot.mount;
  c.sensor = sc.robot.sensor;
  c.encoder_resolution = sc.robot.servo.encoder_resolution_m;
  c.table_stiffness_n_m = sc.table_stiffness_n_m;
  // The axes are the flange's position: the virtual TCP less the tool's offset.
  c.axes_for = [offset](const Eigen::MatrixXd& x) { return shifted(x, -offset); };
  c.axis_response = [offset](const CellRun& r) { return shifted(r.arm(), -offset); };
  c.quiet_cell = [&]() -> std::unique_ptr<CompliantCell> {
    CompliantRobotParams quiet_params = sc.robot;
    quiet_params.sensor.noise_m = 0.0;
    quiet_params.sensor.noise_rad = 0.0;
    auto quiet = std::make_unique<CompliantRobot>(quiet_params);
    quiet->sensor().tare(robot.sensor().tare_offset());
    return quiet;
  };
  c.press = [&](const ForceExperimentConfig& fc) { return run_force_experiment(sc, fc); };
  return run_study(c, opt);
}

StudyResult run_study(const StudyCarrier& carrier, const StudyOptions& opt) {
  StudyResult res;
  CompliantCell& robot = *carrier.robot;
  const double period = robot.period_s();
  const JointVector& q0 = carrier.q0;
  const Eigen::Index axes = q0.size();
  std::uint64_t seed = opt.seed * 7919;
  auto run = [&](const Eigen::MatrixXd& axis_commands) { return run_commands(robot, q0, axis_commands, seed++); };
  auto add = [&](const std::string& experiment, int iteration, const std::string& metric, double value) {
    res.rows.push_back({experiment, iteration, metric, value});
  };
  res.notes.push_back(carrier.description);

  // Tare at rest in free space: the mean reading carries the tool's weight.
  robot.tare(run(q0.replicate(1, 100)).displacement().rowwise().mean());

  // The tool's inertia from a slow run, each axis in turn (quasi-static: the moves' spectra lie
  // far below the mount's modes).
  {
    const Vec3 p0 = carrier.tcp0;
    std::vector<PathLeg> legs;
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 out = p0;
      out[axis] += 0.1;
      legs.push_back({out, 0.8, 0.2});
      legs.push_back({p0, 0.8, 0.2});
    }
    const CellRun slow = run(carrier.axes_for(sample_path(p0, legs, 0.2, 0.4, period)));
    const ToolInertiaFit fit = fit_tool_inertia(slow.arm(), slow.displacement(), period, 5);
    res.notes.push_back("tool inertia (s_a on [1, acceleration], slow axis-by-axis run): " + fit.describe());
    if (!fit.inertia) return res;
    res.feedforward.tool = *fit.inertia;
    const double cz = 1.0 / carrier.mount.stiffness_n_m.z();
    res.notes.push_back(format("  tool mass from the z column: %.3f kg (plant %.3f kg); quasi-static residual %.2g mm",
                               fit.inertia->mass_along_z(cz * (1.0 + opt.calibration_error)), carrier.mount.tool_mass_kg,
                               1e3 * fit.rms_residual));
  }

  // Robot level: the servo's model from a chirp on the commands, its order chosen by where it
  // is right against a multisine on the commands (robot_model_choice.hpp), the robot level's Q
  // from that.
  const Eigen::MatrixXd chirp_q = sample_chirp(q0, 0.2, 40.0, 4.0, 2e-3, 4.0, period, 0.3);
  const std::vector<IoRecord> chirp_record = {{chirp_q, carrier.axis_response(run(chirp_q))}};
  CorrectionOptions robot_correction;
  const double encoder_sigma = carrier.encoder_resolution / std::sqrt(12.0);
  robot_correction.prior_information = std::pow(encoder_sigma / opt.prior_sigma_m, 2);
  const std::vector<Eigen::MatrixXd> robot_training = {carrier.axes_for(axis_by_axis(carrier.tcp0, period)), chirp_q};
  const TestRun robot_run = [&](const Eigen::MatrixXd& command) { return carrier.axis_response(run(command)); };
  Multisine ms = default_multisine(period);
  ms.amplitude_m *= carrier.multisine_scale;
  ms.acceleration_m_s2 *= carrier.multisine_scale;
  std::vector<Eigen::MatrixXcd> robot_measured;
  {
    std::vector<Eigen::MatrixXd> in, out;
    for (int axis = 0; axis < static_cast<int>(axes); ++axis) {
      in.push_back(shifted(multisine_signal(ms, axis, 2, period, static_cast<int>(axes)), q0));
      out.push_back(robot_run(in.back()));
    }
    robot_measured = measured_response(ms, in, out, 2, period);
  }
  const RobotModelChoice choice = choose_robot_model(chirp_record, opt.robot_fir_order, opt.robot_max_na,
                                                     carrier.robot_level_per_axis, ms, robot_measured,
                                                     opt.contraction, period);
  res.notes.push_back(format("robot level model (n_b = %d) from a 0.2-40 Hz chirp, each against a 0.5-%.0f Hz multisine "
                             "(||I - G^-1 G_measured||):",
                             opt.robot_fir_order, ms.frequencies_hz.back()));
  for (const std::string& line : choice.describe()) res.notes.push_back(line);
  if (!choice.ok()) {
    res.notes.push_back("no learning band for the robot level: every model is wrong at every measured frequency, or refused");
    return res;
  }
  const ArxModel& robot_model = *choice.best().fit.model;
  const QFilter robot_q{choice.best().cutoff_hz, period};
  add("robot_model_validation", 0, "output_order_na", choice.best().na);
  add("robot_model_validation", 0, "first_divergent_hz", choice.best().first_divergent_hz);
  add("robot_model_validation", 0, "learning_cutoff_hz", robot_q.cutoff_hz);
  const FilterLearning robot_level = learn_preview_filter(robot_model, robot_training, 0, opt.robot_filter_future,
                                                          opt.robot_iterations, robot_run, robot_correction,
                                                          kDefaultMaxCondition, robot_q, carrier.robot_level_per_axis);
  for (std::size_t j = 0; j < robot_level.steps.size(); ++j) {
    add("robot_level", static_cast<int>(j), "rms_error_mm", 1e3 * robot_level.steps[j].error_rms[0]);
    add("robot_level", static_cast<int>(j), "chirp_rms_error_mm", 1e3 * robot_level.steps[j].error_rms[1]);
    if (j + 1 < robot_level.steps.size() || !robot_level.ok) {
      res.notes.push_back(format("robot level filter regression %zu (eq. 5, n = %d): ", j + 1, opt.robot_filter_future) +
                          robot_level.steps[j].next.describe());
    }
  }
  if (!robot_level.ok) return res;
  res.notes.push_back(format("robot level filter kept: the one run at iteration %d (the least training error)",
                             robot_level.kept_step));
  const PreviewFilter& kr = robot_level.filter;
  res.feedforward.robot_level = kr;

  // End-effector level: the IIR model from a chirp of x_d through the robot level.
  CorrectionOptions tool_correction;
  tool_correction.prior_information = std::pow(carrier.sensor.noise_m / opt.prior_sigma_m, 2);
  auto tool_command = [&](const Eigen::MatrixXd& x_d) { return kr.apply(carrier.axes_for(x_d)); };
  const Eigen::MatrixXd chirp_x = sample_chirp(carrier.tcp0, 0.3, 30.0, 5.0, 3e-3, 4.0, period, 0.3);
  const ModelFit iir = fit_iir({{chirp_x, run(tool_command(chirp_x)).measured_tcp()}}, opt.tool_order, opt.tool_order,
                               Eigen::Matrix3d::Identity());
  res.notes.push_back(format("end-effector IIR (n_a = n_b = %d) from a 0.3-30 Hz chirp: ", opt.tool_order) +
                      iir.describe() + format(", one-step residual %.3g um", 1e6 * iir.rms_residual));
  if (!iir.model) return res;

  // Where the model can be trusted: its response against a multisine measured through the same
  // levels, and the learning loop's Q from it (every measured frequency contracts by 1/2).
  std::vector<Eigen::MatrixXd> ms_in, ms_out;
  for (int axis = 0; axis < 3; ++axis) {
    ms_in.push_back(shifted(multisine_signal(ms, axis, 2, period), carrier.tcp0));
    ms_out.push_back(run(tool_command(ms_in.back())).measured_tcp());
  }
  const std::vector<double> rho = relative_model_error(*iir.model, ms, measured_response(ms, ms_in, ms_out, 2, period), period);
  const QFilter q{learning_cutoff_hz(ms, rho, opt.contraction), period};
  {
    double first_bad = -1.0;
    for (std::size_t i = 0; i < rho.size() && first_bad < 0.0; ++i) {
      if (rho[i] >= 1.0) first_bad = ms.frequencies_hz[i];
    }
    res.notes.push_back(format("IIR model against a 0.5-%.0f Hz multisine: ||I - G^-1 G_measured|| first reaches 1 at %.1f Hz; "
                               "learning filter Q cut off at %.1f Hz (every measured |Q| rho <= %.2f)",
                               ms.frequencies_hz.back(), first_bad, q.cutoff_hz, opt.contraction));
    add("model_validation", 0, "first_divergent_hz", first_bad);
  }
  if (!(q.cutoff_hz > 0.0)) {
    res.notes.push_back("no learning band: the model is wrong at every measured frequency");
    return res;
  }

  // Free motion: iterate on the back-and-forth path, judged by the true TCP.
  const Eigen::MatrixXd xt = back_and_forth_z(carrier.tcp0, period);
  std::vector<CellRun> runs;
  const TestRun tool_run = [&](const Eigen::MatrixXd& x_d) {
    runs.push_back(run(tool_command(x_d)));
    return runs.back().measured_tcp();
  };
  const auto steps = learn_command(*iir.model, xt, xt, opt.tool_iterations, tool_run, tool_correction, q);
  // What the learning hands on (to the plots' "after", to step 3's training) is the command
  // whose run measured best, x_a + s_a against x_t: what a robot controller can judge by.
  const std::size_t kept = least_error_step(steps);
  res.kept_iteration = static_cast<int>(kept);
  res.notes.push_back(format("end-effector command kept: iteration %zu of %zu (the least measured error, "
                             "RMS of x_t - (x_a + s_a) %.4g mm)",
                             kept, steps.size() - 1, 1e3 * steps[kept].error_rms));
  for (std::size_t j = 0; j < runs.size(); ++j) {
    const Eigen::MatrixXd e = runs[j].true_tcp() - xt;
    const int it = static_cast<int>(j);
    add("free_motion", it, "rms_error_mm", 1e3 * rms_norm(e));
    add("free_motion", it, "max_error_mm", 1e3 * max_norm(e));
    add("free_motion", it, "after_stop_rms_error_mm", 1e3 * tail_rms(e, 0.8, period));
    const Eigen::MatrixXd tilt = runs[j].true_displacement().row(4);
    add("free_motion", it, "tilt_rms_mrad", 1e3 * rms(tilt));
    add("free_motion", it, "after_stop_tilt_rms_mrad", 1e3 * tail_rms(tilt, 0.8, period));
  }
  if (opt.record) {
    res.before = trace_of(runs.front(), xt, period);
    res.after = trace_of(runs[kept], xt, period);
  }

  // What limits the damping of the tilting oscillation, measured: where it rings, where the
  // learning stops, what rings after learning, the learning without the tilt's band, and the
  // learning with a sensor that has no noise.
  {
    const Eigen::Index tail = std::lround(0.8 / period);
    const double tilt_hz = dominant_frequency_hz(runs.front().true_displacement().row(4).tail(tail), period, 1.0, 60.0);
    const Eigen::MatrixXd last = (runs.back().true_tcp() - xt).rightCols(tail);
    Eigen::Index worst = 0;
    last.rowwise().squaredNorm().maxCoeff(&worst);
    add("oscillation", 0, "tilt_mode_hz", tilt_hz);
    add("oscillation", 0, "learning_cutoff_hz", q.cutoff_hz);
    add("oscillation", opt.tool_iterations, "after_stop_error_hz", dominant_frequency_hz(last.row(worst), period, 1.0, 60.0));
    auto judge = [&](const std::string& experiment, const CellRun& r, bool with_rms) {
      const Eigen::MatrixXd e = r.true_tcp() - xt;
      if (with_rms) add(experiment, opt.tool_iterations, "rms_error_mm", 1e3 * rms_norm(e));
      add(experiment, opt.tool_iterations, "after_stop_rms_error_mm", 1e3 * tail_rms(e, 0.8, period));
      add(experiment, opt.tool_iterations, "after_stop_tilt_rms_mrad",
          1e3 * tail_rms(r.true_displacement().row(4), 0.8, period));
    };
    runs.clear();
    learn_command(*iir.model, xt, xt, opt.tool_iterations, tool_run, tool_correction, QFilter{0.5 * tilt_hz, period});
    judge("free_motion_q_below_tilt", runs.back(), true);
    const std::unique_ptr<CompliantCell> quiet = carrier.quiet_cell();
    CellRun quiet_run;
    int quiet_iteration = 0;
    const TestRun quiet_test = [&](const Eigen::MatrixXd& x_d) {
      quiet_run = run_commands(*quiet, q0, tool_command(x_d), seed++);
      add("free_motion_noise_free", quiet_iteration++, "rms_error_mm", 1e3 * rms_norm(quiet_run.true_tcp() - xt));
      return quiet_run.measured_tcp();
    };
    learn_command(*iir.model, xt, xt, opt.tool_iterations, quiet_test, tool_correction, q);
    judge("free_motion_noise_free", quiet_run, false);
  }

  // Step 3: the filter of eq. 10 regressed from the optimised runs.
  std::vector<FilterRecord> training = {{xt, steps[kept].command}};
  for (const Eigen::MatrixXd& path : {axis_by_axis(carrier.tcp0, period), back_and_forth_z_slow(carrier.tcp0, period)}) {
    runs.clear();
    const auto s = learn_command(*iir.model, path, path, opt.training_iterations, tool_run, tool_correction, q);
    training.push_back({path, s[least_error_step(s)].command});
  }
  const FilterFit ke = fit_preview_filter(training, opt.tool_filter_past, opt.tool_filter_future);
  res.notes.push_back(format("end-effector filter (eq. 10, n1 = %d, n2 = %d) from 3 optimised paths: ",
                             opt.tool_filter_past, opt.tool_filter_future) +
                      ke.describe());
  if (!ke.filter) return res;
  res.feedforward.end_effector = *ke.filter;

  const Eigen::MatrixXd xu = unseen_path(carrier.tcp0, period);
  const CellRun u0 = run(tool_command(xu));
  const CellRun u1 = run(tool_command(ke.filter->apply(xu)));
  add("unseen", 0, "rms_error_mm", 1e3 * rms_norm(u0.true_tcp() - xu));
  add("unseen", 1, "rms_error_mm", 1e3 * rms_norm(u1.true_tcp() - xu));
  if (opt.record) {
    res.unseen_before = trace_of(u0, xu, period);
    res.unseen_after = trace_of(u1, xu, period);
  }

  // Force control on the table, with the identified tool and the calibrated compliances.
  ForceExperimentConfig fc;
  fc.seed = seed++;
  fc.law.period_s = period;
  fc.law.sensor_compliance_m_n = carrier.mount.stiffness_n_m.cwiseInverse() * (1.0 + opt.calibration_error);
  fc.law.environment_compliance_m_n = Vec3::Constant(opt.environment_belief / carrier.table_stiffness_n_m);
  fc.law.tool = res.feedforward.tool;
  const double mass = res.feedforward.tool.mass_along_z(fc.law.sensor_compliance_m_n.z());
  fc.law.max_speed_m_s = approach_speed(fc.desired_force_n, 0.2, 1.0 / fc.law.environment_compliance_m_n.z(), mass);
  res.notes.push_back(format("force law: approach %.2f mm/s (impact <= 20 %% of f_d on the believed object), f_d = %.0f N",
                             1e3 * fc.law.max_speed_m_s, fc.desired_force_n));
  const ForceExperimentResult force = carrier.press(fc);
  add("force_control", 0, "settling_error_pct", force.settling_error_pct);
  add("force_control", 0, "overshoot_pct", force.overshoot_pct);
  if (opt.record) res.force_trace = force.trace;
  ForceExperimentConfig printed = fc;
  printed.law.form = ContactDisplacement::kSensor;
  const ForceExperimentResult literal = carrier.press(printed);
  add("force_control_eq2_as_printed", 0, "settling_error_pct", literal.settling_error_pct);
  add("force_control_eq2_as_printed", 0, "overshoot_pct", literal.overshoot_pct);
  // Where each form settles, from the compliances alone (control/compliant/pose_force_law.hpp):
  // the contact-scaled form at f̂ = f_d, i.e. f = Ĉ_s / C_s f_d; the printed form at
  // ŝ_ac = Ĉ_t f_d, i.e. f = Ĉ_t / C_s f_d. The sensor's quantum and noise on the contact
  // displacement C_s f_d bound what the runs may differ from that by.
  const double true_cz = 1.0 / carrier.mount.stiffness_n_m.z();
  const double believed_cz = fc.law.sensor_compliance_m_n.z();
  const double believed_ct = believed_cz + fc.law.environment_compliance_m_n.z();
  const double predicted_total_pct = 100.0 * std::abs(believed_cz / true_cz - 1.0);
  const double predicted_printed_pct = 100.0 * std::abs(believed_ct / true_cz - 1.0);
  const double resolution_pct =
      100.0 * (carrier.sensor.resolution_m + carrier.sensor.noise_m) / (true_cz * fc.desired_force_n);
  add("force_control", 0, "predicted_settling_error_pct", predicted_total_pct);
  add("force_control_eq2_as_printed", 0, "predicted_settling_error_pct", predicted_printed_pct);

  res.feedforward.robot = carrier.robot_name;
  res.feedforward.axes = carrier.axis_names;
  res.feedforward.period_ns = std::llround(period * 1e9);
  res.feedforward.sensor_compliance_m_n = fc.law.sensor_compliance_m_n;

  // The claims, from the rows above.
  auto value = [&](const std::string& experiment, int iteration, const std::string& metric) {
    for (const StudyRow& r : res.rows) {
      if (r.experiment == experiment && r.iteration == iteration && r.metric == metric) return r.value;
    }
    return std::nan("");
  };
  const double free0 = value("free_motion", 0, "rms_error_mm");
  const double free_n = value("free_motion", opt.tool_iterations, "rms_error_mm");
  res.claims.push_back({"free-motion error falls to <= 10 % of the uncompensated one within the iterations",
                        free_n <= 0.1 * free0,
                        format("iteration %d: %.4f mm", opt.tool_iterations, free_n) +
                            format(" = %.1f %% of %.4f mm", 100.0 * free_n / free0, free0)});
  {
    // The nominal case (the sensor only quantises): the error falls at every iteration until
    // it is within 1 % of the lowest it reaches, where quantisation moves it either way.
    double floor = free0;
    for (int j = 0; j <= opt.tool_iterations; ++j) floor = std::min(floor, value("free_motion_noise_free", j, "rms_error_mm"));
    int falls = 0;
    bool monotone = true;
    for (int j = 1; j <= opt.tool_iterations && monotone; ++j) {
      const double before = value("free_motion_noise_free", j - 1, "rms_error_mm");
      if (before <= 1.01 * floor) break;
      monotone = value("free_motion_noise_free", j, "rms_error_mm") < before;
      falls += monotone ? 1 : 0;
    }
    res.claims.push_back({"nominal case: the error falls at every iteration down to its floor (within 1 %)",
                          monotone && falls >= 1,
                          format("%d falls to the floor %.4f mm (%.1f %% of iteration 0)", falls, floor,
                                 100.0 * floor / value("free_motion_noise_free", 0, "rms_error_mm"))});
  }
  const double unseen0 = value("unseen", 0, "rms_error_mm");
  const double unseen1 = value("unseen", 1, "rms_error_mm");
  res.claims.push_back({"the regressed filter halves the error on the unseen path", unseen1 <= 0.5 * unseen0,
                        format("%.4f mm = %.1f %% of %.4f mm", unseen1, 100.0 * unseen1 / unseen0, unseen0)});
  res.claims.push_back({"force settles within 2 %", force.settling_error_pct <= 2.0,
                        format("|f - f_d| / f_d = %.2f %% (mean %.2f N over the last 0.2 s)", force.settling_error_pct,
                               force.mean_force_n)});
  res.claims.push_back(
      {"both forms of eq. 2 settle where the compliances predict, within the sensor's resolution",
       std::abs(force.settling_error_pct - predicted_total_pct) <= resolution_pct &&
           std::abs(literal.settling_error_pct - predicted_printed_pct) <= resolution_pct,
       format("contact-scaled %.2f %% (predicted %.2f %%), as printed %.2f %% (predicted %.2f %%), resolution %.2f %%",
              force.settling_error_pct, predicted_total_pct, literal.settling_error_pct, predicted_printed_pct,
              resolution_pct)});
  res.claims.push_back({"force overshoots <= 20 %", force.overshoot_pct <= 20.0,
                        format("overshoot %.2f %%", force.overshoot_pct)});
  res.complete = true;
  return res;
}

}  // namespace motion::control
