#include "config/schema.hpp"

namespace motion::config {

// Required keys, and why. Everything else has the default written in config.hpp.
//
//   axes, buses, groups       the machine itself: no default arm is guessed for a real one
//   axes[].name               everything refers to axes by name
//   axes[].torque_limit_nm, velocity_limit_rad_s, position_min_rad, position_max_rad
//                             safety limits: a silent default could exceed what the machine
//                             tolerates, so they must be written down for each axis
//   buses[].name, buses[].axes
//   groups[].name, groups[].axes
//   groups[].pid, pid.gains, gains[].kp
//                             when law is pid: no gain is safe for every inertia
//   program.group, program.waypoints
//                             when the program is enabled (waypoints: unless it has a circle)
//   groups[].impedance and each axis's inertia, damping, stiffness
//                             when law is impedance: the target is the user's to state
//   groups[].feedforward, groups[].compliant_force.object_stiffness_n_m
//                             when law is compliant_force: what was learned, and what the
//                             controller believes of the object, are the user's to give
//   buses[].environment.planes[].point_m, stiffness_n_m
//                             a surface has no default place or hardness
//   program.circle.centre_m, radius_m, and duration_s (quintic) or speed_m_s and
//   acceleration_m_s2 (trapezoid)
//                             the path itself: nothing about it can be guessed
//
// A missing `program` section means no program (enabled = false); a missing rt, log or clock
// keeps the defaults. Empty axes, buses, groups or waypoints are errors.

namespace {

constexpr std::int64_t kMinPeriodUs = 50;       // 20 kHz: beyond what a Linux thread keeps
constexpr std::int64_t kMaxPeriodUs = 100'000;  // 10 Hz
constexpr int kMaxPriority = 99;
constexpr int kMaxCpu = 1023;  // CPU_SETSIZE − 1
constexpr int kMaxStackPrefaultKib = 64 * 1024;
constexpr int kMaxSubsteps = 1000;
constexpr int kMaxReadyCycles = 1'000'000;
constexpr int kMaxRecorderCycles = 100'000;  // 8 axes × 100k cycles stays a few tens of MB
constexpr double kDefaultVelocityFaultFactor = 1.5;

/// A word of `E`'s table read into its enumerator; an unknown word is reported with the list
/// and the nearest word, and `out` keeps its default.
template <class E>
bool read_choice(MapReader& m, std::string_view key, Need need, E& out) {
  std::string word(word_of(out));
  if (!m.read(key, need, word, one_of(words_of<E>()))) return false;
  out = *parse_word<E>(word);
  return true;
}

void read_rt(MapReader& m, RtConfig& rt) {
  m.optional("period_us", rt.period_us, in_range(kMinPeriodUs, kMaxPeriodUs));
  m.optional("shift_us", rt.shift_us, at_least<std::int64_t>(0));
  m.optional("priority", rt.priority, in_range(0, kMaxPriority));
  m.optional("cpu", rt.cpu, in_range(-1, kMaxCpu));
  m.optional("lock_memory", rt.lock_memory);
  m.optional("enforce", rt.enforce);
  m.optional("overrun_limit", rt.overrun_limit, at_least(1));
  m.optional("stack_prefault_kib", rt.stack_prefault_kib, in_range(0, kMaxStackPrefaultKib));
  m.optional("ready_after_cycles", rt.ready_after_cycles, in_range(1, kMaxReadyCycles));
  m.optional("test_stall_after_cycles", rt.test_stall_after_cycles, at_least<std::int64_t>(0));
}

void read_recorder(MapReader& m, RecorderConfig& r) {
  m.optional("cycles", r.cycles, in_range(1, kMaxRecorderCycles));
  m.optional("directory", r.directory, non_empty());
}

void read_dds(MapReader& m, DdsConfig& d) {
  m.optional("enabled", d.enabled);
  m.optional("domain_id", d.domain_id, in_range(0, 232));
  m.optional("participant_name", d.participant_name, non_empty());
  m.optional("shared_memory", d.shared_memory);
  m.optional("udp_interfaces", d.udp_interfaces);
  m.optional("initial_peers", d.initial_peers);
  m.optional("state_decimation", d.state_decimation, in_range(1, 1000));
  m.optional("state_batch", d.state_batch, in_range(1, 100));
  m.optional("joint_states_rate_hz", d.joint_states_rate_hz, in_range(0.0, 1000.0));
  m.optional("stats_rate_hz", d.stats_rate_hz, in_range(0.1, 100.0));
  m.optional("frame_id", d.frame_id);
  m.map("security", Need::kOptional, [&d](MapReader& s) {
    s.optional("enabled", d.security.enabled);
    s.read("pki_dir", d.security.enabled ? Need::kRequired : Need::kOptional, d.security.pki_dir, non_empty());
    s.optional("identity", d.security.identity, non_empty());
  });
}

void read_estop(MapReader& m, EStopConfig& e) { m.optional("input_file", e.input_file, non_empty()); }

void read_log(MapReader& m, LogConfig& log) {
  m.optional("level", log.level, one_of(choices::kLogLevels));
  m.optional("status_interval_s", log.status_interval_s, non_negative());
}

void read_friction(MapReader& m, FrictionConfig& f) {
  m.optional("coulomb_nm", f.coulomb_nm, non_negative());
  m.optional("static_nm", f.static_nm, non_negative());
  m.optional("stribeck_velocity_rad_s", f.stribeck_velocity_rad_s, positive());
  m.optional("viscous_nm_s", f.viscous_nm_s, non_negative());
}

void read_can_drive(MapReader& m, CanDriveConfig& c) {
  m.required("node_id", c.node_id, in_range(1, 127));
  read_choice(m, "mode", Need::kOptional, c.mode);
  m.optional("gear_ratio", c.gear_ratio, positive());
  m.optional("rated_torque_mnm", c.rated_torque_mnm, in_range(1, 1000000));
  m.optional("heartbeat_producer_ms", c.heartbeat_producer_ms, positive());
  m.optional("heartbeat_consumer_ms", c.heartbeat_consumer_ms, positive());
  m.optional("abort_connection_option", c.abort_connection_option, in_range(0, 3));
  m.optional("rpdos", c.rpdos);
  m.optional("tpdos", c.tpdos);
}

void read_ethercat_drive(MapReader& m, EthercatDriveConfig& e) {
  m.required("position", e.position, in_range(0, 65535));
  m.optional("vendor_id", e.vendor_id, in_range<std::int64_t>(0, 0xFFFFFFFF));
  m.optional("product_code", e.product_code, in_range<std::int64_t>(0, 0xFFFFFFFF));
  read_choice(m, "mode", Need::kOptional, e.mode);
  m.optional("gear_ratio", e.gear_ratio, positive());
  m.optional("rated_torque_mnm", e.rated_torque_mnm, in_range(1, 1000000));
  m.optional("rx_objects", e.rx_objects);
  m.optional("tx_objects", e.tx_objects);
}

void read_axis(MapReader& m, AxisConfig& a) {
  m.required("name", a.name, non_empty());
  m.required("torque_limit_nm", a.torque_limit_nm, positive());
  m.required("velocity_limit_rad_s", a.velocity_limit_rad_s, positive());
  m.optional("acceleration_limit_rad_s2", a.acceleration_limit_rad_s2, positive());
  m.optional("jerk_limit_rad_s3", a.jerk_limit_rad_s3, positive());
  const bool have_min = m.required("position_min_rad", a.position_min_rad);
  const bool have_max = m.required("position_max_rad", a.position_max_rad);
  m.optional("following_error_limit_rad", a.following_error_limit_rad, positive());
  m.optional("following_error_velocity_gain_s", a.following_error_velocity_gain_s, non_negative());
  if (!m.optional("velocity_fault_rad_s", a.velocity_fault_rad_s, positive())) {
    a.velocity_fault_rad_s = kDefaultVelocityFaultFactor * a.velocity_limit_rad_s;
  }
  if (!m.optional("drive_rated_torque_nm", a.drive_rated_torque_nm, positive())) {
    a.drive_rated_torque_nm = a.torque_limit_nm;
  }
  m.optional("encoder_counts_per_rev", a.encoder_counts_per_rev, positive());
  m.optional("inertia_kgm2", a.inertia_kgm2, positive());
  const bool have_initial = m.optional("initial_position_rad", a.initial_position_rad);
  m.map("friction", Need::kOptional, [&a](MapReader& f) { read_friction(f, a.friction); });
  m.map("can", Need::kOptional, [&a](MapReader& c) { read_can_drive(c, a.can); });
  m.map("ethercat", Need::kOptional, [&a](MapReader& e) { read_ethercat_drive(e, a.ethercat); });

  Diagnostics& d = m.diagnostics();
  if (have_min && have_max && !(a.position_min_rad < a.position_max_rad)) {
    d.error(d.where(m.path_of("position_max_rad")), m.path_of("position_max_rad"),
            "must be greater than position_min_rad (" + format_number(a.position_min_rad) +
                "), got " + format_number(a.position_max_rad));
  } else if (have_min && have_max && !d.failed(m.path_of("initial_position_rad")) &&
             (a.initial_position_rad < a.position_min_rad ||
              a.initial_position_rad > a.position_max_rad)) {
    const std::string key = m.path_of("initial_position_rad");
    d.error(have_initial ? d.where(key) : m.location(), key,
            "must be within [position_min_rad, position_max_rad] = [" +
                format_number(a.position_min_rad) + ", " + format_number(a.position_max_rad) +
                "], got " + format_number(a.initial_position_rad));
  }
}

Check<std::vector<double>> three_numbers();

Check<std::vector<double>> three_non_negative() {
  return [](const std::vector<double>& v) -> std::optional<std::string> {
    if (auto why = three_numbers()(v)) return why;
    for (double x : v) {
      if (x < 0.0) return "must be >= 0 each, got " + format_number(x);
    }
    return std::nullopt;
  };
}

void read_contact_plane(MapReader& m, ContactPlaneConfig& p) {
  m.required("point_m", p.point_m, three_numbers());
  m.optional("normal", p.normal, three_numbers());
  m.required("stiffness_n_m", p.stiffness_n_m, positive());
  m.optional("damping_n_s_m", p.damping_n_s_m, non_negative());
  m.optional("friction_coefficient", p.friction_coefficient, non_negative());
  m.optional("friction_velocity_m_s", p.friction_velocity_m_s, positive());
}

void read_force_sensor(MapReader& m, ForceSensorConfig& s) {
  s.enabled = true;
  m.optional("force_noise_n", s.force_noise_n, three_non_negative());
  m.optional("torque_noise_nm", s.torque_noise_nm, three_non_negative());
  m.optional("force_bias_n", s.force_bias_n, three_numbers());
  m.optional("torque_bias_nm", s.torque_bias_nm, three_numbers());
  m.optional("force_range_n", s.force_range_n, positive());
  m.optional("torque_range_nm", s.torque_range_nm, positive());
  m.optional("cutoff_hz", s.cutoff_hz, positive());
  m.optional("seed", s.seed, at_least<std::int64_t>(0));
  m.optional("tare_samples", s.tare_samples, in_range(0, 100000));
}

void read_environment(MapReader& m, EnvironmentConfig& e) {
  e.enabled = true;
  m.list(
      "planes", Need::kOptional, [&e](MapReader& item, std::size_t) { read_contact_plane(item, e.planes.emplace_back()); });
  m.map("sensor", Need::kOptional, [&e](MapReader& s) { read_force_sensor(s, e.sensor); });
}

void read_bus(MapReader& m, BusConfig& b) {
  m.required("name", b.name, non_empty());
  read_choice(m, "backend", Need::kOptional, b.backend);
  read_choice(m, "plant", Need::kOptional, b.plant);
  m.optional("substeps", b.substeps, in_range(1, kMaxSubsteps));
  m.optional("sync_period_us", b.sync_period_us, in_range(kMinPeriodUs, kMaxPeriodUs));
  m.read("robot", plant_has_robot(b.plant) ? Need::kRequired : Need::kOptional, b.robot, non_empty());
  m.optional("joint_stiffness_nm_rad", b.joint_stiffness_nm_rad, positive());
  m.read("interface", b.backend == BackendKind::kEthercat ? Need::kRequired : Need::kOptional, b.interface, non_empty());
  m.optional("bitrate_bps", b.bitrate_bps, in_range(10000, 1000000));
  m.optional("master_heartbeat_ms", b.master_heartbeat_ms, positive());
  m.optional("drive_consumer_time_ms", b.drive_consumer_time_ms, positive());
  m.optional("boot_timeout_ms", b.boot_timeout_ms, positive());
  m.optional("stale_after_cycles", b.stale_after_cycles, in_range(1, 1000));
  m.optional("frame_error_limit", b.frame_error_limit, in_range(1, 1000));
  m.optional("sync0_shift_us", b.sync0_shift_us, in_range(0.0, 1e6));
  m.optional("lost_frame_limit", b.lost_frame_limit, in_range(1, 1000));
  m.optional("wkc_error_limit", b.wkc_error_limit, in_range(1, 1000));
  m.optional("watchdog_ms", b.watchdog_ms, in_range(1.0, 10000.0));
  m.required("axes", b.axes, min_items<std::string>(1));
  m.map("environment", Need::kOptional, [&b](MapReader& e) { read_environment(e, b.environment); });
}

void read_gains(MapReader& m, PidGainsConfig& g) {
  m.required("kp", g.kp, non_negative());
  m.optional("ki", g.ki, non_negative());
  m.optional("kd", g.kd, non_negative());
  m.optional("kaw", g.kaw, non_negative());
}

void read_pid(MapReader& m, PidConfig& pid) {
  read_choice(m, "anti_windup", Need::kOptional, pid.anti_windup);
  m.optional("gravity_feedforward", pid.gravity_feedforward);
  m.list(
      "gains", Need::kRequired,
      [&pid](MapReader& item, std::size_t) { read_gains(item, pid.gains.emplace_back()); }, 1);
}

void read_ctc(MapReader& m, CtcConfig& c) {
  m.list(
      "gains", Need::kRequired,
      [&c](MapReader& item, std::size_t) {
        auto& g = c.gains.emplace_back();
        item.required("natural_frequency_rad_s", g.natural_frequency_rad_s, positive());
        item.required("damping_ratio", g.damping_ratio, positive());
      },
      1);
}

void read_passivity_gains(MapReader& m, std::vector<PassivityGainsConfig>& gains) {
  m.list(
      "gains", Need::kRequired,
      [&gains](MapReader& item, std::size_t) {
        auto& g = gains.emplace_back();
        item.required("lambda_rad_s", g.lambda_rad_s, positive());
        item.required("k_nm_s", g.k_nm_s, positive());
      },
      1);
}

void read_robust_ctc(MapReader& m, RobustCtcConfig& c) {
  read_passivity_gains(m, c.gains);
  m.optional("rho", c.rho, non_negative());
  m.optional("epsilon", c.epsilon, positive());
}

void read_adaptive_ctc(MapReader& m, AdaptiveCtcConfig& c) {
  read_passivity_gains(m, c.gains);
  m.optional("adaptation_gain", c.adaptation_gain, non_negative());
  m.optional("torque_scale", c.torque_scale);
  m.optional("constant_bias", c.constant_bias);
}

void read_impedance_axis(MapReader& m, ImpedanceAxisConfig& a) {
  a.given = true;
  m.required("inertia", a.inertia, positive());
  m.required("damping", a.damping, positive());
  m.required("stiffness", a.stiffness, positive());
}

// The task axes the robot has, and the discrete-time rule at the period, are the daemon's
// check (daemon/assembly/impedance_checks.cpp): they need the robot and the law.
void read_impedance(MapReader& m, ImpedanceConfig& c) {
  c.enabled = true;
  for (std::size_t i = 0; i < kTaskAxisNames.size(); ++i) {
    m.map(kTaskAxisNames[i], Need::kOptional, [&c, i](MapReader& a) { read_impedance_axis(a, c.axes[i]); });
  }
  read_choice(m, "wrench", Need::kOptional, c.wrench);
  m.optional("posture_frequency_rad_s", c.posture_frequency_rad_s, non_negative());
  m.optional("posture_damping_ratio", c.posture_damping_ratio, non_negative());
  m.optional("max_apparent_mass_kg", c.max_apparent_mass_kg, positive());
  m.optional("characteristic_length_m", c.characteristic_length_m, positive());
  m.optional("force_bandwidth_rad_s", c.force_bandwidth_rad_s, positive());
  m.optional("force_offset_limit_m", c.force_offset_limit_m, positive());
  m.optional("force_offset_rate_m_s", c.force_offset_rate_m_s, positive());
  m.optional("gain_ramp_s", c.gain_ramp_s, positive());
}

// What the feedforward file holds, and whether it fits the robot and the period, is the
// daemon's check (daemon/assembly/compliant_checks.cpp).
void read_compliant_force(MapReader& m, CompliantForceConfig& c) {
  c.enabled = true;
  m.required("object_stiffness_n_m", c.object_stiffness_n_m, positive());
  m.optional("impact_fraction", c.impact_fraction, positive());
  m.optional("end_effector_feedforward", c.end_effector_feedforward);
}

void read_group(MapReader& m, GroupConfig& g) {
  m.required("name", g.name, non_empty());
  m.required("axes", g.axes, min_items<std::string>(1));
  read_choice(m, "law", Need::kOptional, g.law);
  m.optional("velocity_filter_hz", g.velocity_filter_hz, positive());
  m.optional("friction_feedforward", g.friction_feedforward);
  m.read("model", Need::kOptional, g.model, non_empty());
  const auto need = [&g](LawKind law) { return g.law == law ? Need::kRequired : Need::kOptional; };
  m.map("pid", need(LawKind::kPid), [&g](MapReader& pid) { read_pid(pid, g.pid); });
  m.map("ctc", need(LawKind::kCtc), [&g](MapReader& c) { read_ctc(c, g.ctc); });
  m.map("robust_ctc", need(LawKind::kRobustCtc), [&g](MapReader& c) { read_robust_ctc(c, g.robust_ctc); });
  m.map("adaptive_ctc", need(LawKind::kAdaptiveCtc), [&g](MapReader& c) { read_adaptive_ctc(c, g.adaptive_ctc); });
  m.map("impedance", need(LawKind::kImpedance), [&g](MapReader& c) { read_impedance(c, g.impedance); });
  m.read("feedforward", need(LawKind::kCompliantForce), g.feedforward, non_empty());
  m.map("compliant_force", need(LawKind::kCompliantForce),
        [&g](MapReader& c) { read_compliant_force(c, g.compliant_force); });
}

Check<std::vector<double>> three_numbers() {
  return [](const std::vector<double>& v) -> std::optional<std::string> {
    if (v.size() == 3) return std::nullopt;
    return "must be [x, y, z], got " + std::to_string(v.size()) + (v.size() == 1 ? " number" : " numbers");
  };
}

void read_circle(MapReader& m, CircleConfig& c) {
  c.enabled = true;
  m.required("centre_m", c.centre_m, three_numbers());
  m.required("radius_m", c.radius_m, positive());
  m.optional("normal", c.normal, three_numbers());
  m.optional("start_direction", c.start_direction, three_numbers());
  read_choice(m, "time_law", Need::kOptional, c.time_law);
  const auto need = [&c](CircleTimeLaw law) { return c.time_law == law ? Need::kRequired : Need::kOptional; };
  m.read("duration_s", need(CircleTimeLaw::kQuintic), c.duration_s, positive());
  m.read("speed_m_s", need(CircleTimeLaw::kTrapezoid), c.speed_m_s, positive());
  m.read("acceleration_m_s2", need(CircleTimeLaw::kTrapezoid), c.acceleration_m_s2, positive());
}

void read_program(MapReader& m, ProgramConfig& p) {
  m.optional("enabled", p.enabled);
  const Need need = p.enabled ? Need::kRequired : Need::kOptional;
  m.optional("auto_enable", p.auto_enable);
  m.read("group", need, p.group, non_empty());
  // A program traces a circle or passes waypoints: one of the two.
  m.map("circle", Need::kOptional, [&p](MapReader& c) { read_circle(c, p.circle); });
  m.read("waypoints", p.circle.enabled ? Need::kOptional : need, p.waypoints, min_items<std::vector<double>>(1));
  m.optional("move_time_s", p.move_time_s, positive());
  m.optional("dwell_s", p.dwell_s, non_negative());
  m.optional("repeat", p.repeat);
}

}  // namespace

Config read_config(const YAML::Node& root, Diagnostics& diag) {
  Config config;
  config.source = diag.file();
  MapReader top(root, "", location_of(root.Mark()), diag);
  read_choice(top, "clock", Need::kOptional, config.clock);
  top.map("rt", Need::kOptional, [&config](MapReader& m) { read_rt(m, config.rt); });
  top.map("log", Need::kOptional, [&config](MapReader& m) { read_log(m, config.log); });
  top.list(
      "axes", Need::kRequired,
      [&config](MapReader& m, std::size_t) { read_axis(m, config.axes.emplace_back()); }, 1);
  top.list(
      "buses", Need::kRequired,
      [&config](MapReader& m, std::size_t) { read_bus(m, config.buses.emplace_back()); }, 1);
  top.list(
      "groups", Need::kRequired,
      [&config](MapReader& m, std::size_t) { read_group(m, config.groups.emplace_back()); }, 1);
  if (!top.map("program", Need::kOptional,
               [&config](MapReader& m) { read_program(m, config.program); })) {
    config.program.enabled = false;
  }
  top.map("recorder", Need::kOptional, [&config](MapReader& m) { read_recorder(m, config.recorder); });
  top.map("estop", Need::kOptional, [&config](MapReader& m) { read_estop(m, config.estop); });
  top.map("dds", Need::kOptional, [&config](MapReader& m) { read_dds(m, config.dds); });
  for (auto& b : config.buses) {
    if (b.sync_period_us == 0) b.sync_period_us = config.rt.period_us;
  }
  top.finish();
  return config;
}

}  // namespace motion::config
