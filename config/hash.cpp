#include "config/hash.hpp"

#include <array>
#include <charconv>

namespace motion::config {
namespace {

class Canonical {
 public:
  void put(const std::string& key, const std::string& value) { out_ += key + "=" + value + "\n"; }
  void put(const std::string& key, double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    put(key, std::string(buffer.data(), result.ptr));
  }
  void put(const std::string& key, std::int64_t value) { put(key, std::to_string(value)); }
  void put(const std::string& key, int value) { put(key, std::to_string(value)); }
  void put(const std::string& key, bool value) { put(key, std::string(value ? "true" : "false")); }
  // Strings are length-prefixed, so no name can forge a line break into another key.
  void put_string(const std::string& key, const std::string& value) {
    put(key, std::to_string(value.size()) + ":" + value);
  }
  /// An enum as the word the configuration writes for it, so the text (and the hash) reads
  /// the same as when these were strings.
  template <class E>
  void put_word(const std::string& key, E value) {
    put_string(key, std::string(word_of(value)));
  }
  void put_names(const std::string& key, const std::vector<std::string>& names) {
    put(key + ".size", static_cast<std::int64_t>(names.size()));
    for (std::size_t i = 0; i < names.size(); ++i)
      put_string(key + "[" + std::to_string(i) + "]", names[i]);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

std::string at(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

void put_triple(Canonical& k, const std::string& key, const std::vector<double>& v) {
  for (std::size_t j = 0; j < v.size(); ++j) k.put(at(key, j), v[j]);
}

void put_environment(Canonical& k, const std::string& p, const EnvironmentConfig& e) {
  k.put(p + "planes.size", static_cast<std::int64_t>(e.planes.size()));
  for (std::size_t j = 0; j < e.planes.size(); ++j) {
    const ContactPlaneConfig& pl = e.planes[j];
    const std::string q = at(p + "planes", j) + ".";
    put_triple(k, q + "point_m", pl.point_m);
    put_triple(k, q + "normal", pl.normal);
    k.put(q + "stiffness_n_m", pl.stiffness_n_m);
    k.put(q + "damping_n_s_m", pl.damping_n_s_m);
    k.put(q + "friction_coefficient", pl.friction_coefficient);
    k.put(q + "friction_velocity_m_s", pl.friction_velocity_m_s);
  }
  if (!e.sensor.enabled) return;
  const ForceSensorConfig& s = e.sensor;
  const std::string q = p + "sensor.";
  put_triple(k, q + "force_noise_n", s.force_noise_n);
  put_triple(k, q + "torque_noise_nm", s.torque_noise_nm);
  put_triple(k, q + "force_bias_n", s.force_bias_n);
  put_triple(k, q + "torque_bias_nm", s.torque_bias_nm);
  k.put(q + "force_range_n", s.force_range_n);
  k.put(q + "torque_range_nm", s.torque_range_nm);
  k.put(q + "cutoff_hz", s.cutoff_hz);
  k.put(q + "seed", s.seed);
  k.put(q + "tare_samples", s.tare_samples);
}

void put_impedance(Canonical& k, const std::string& p, const ImpedanceConfig& c) {
  for (std::size_t j = 0; j < kTaskAxisNames.size(); ++j) {
    const ImpedanceAxisConfig& a = c.axes[j];
    if (!a.given) continue;
    const std::string q = p + std::string(kTaskAxisNames[j]) + ".";
    k.put(q + "inertia", a.inertia);
    k.put(q + "damping", a.damping);
    k.put(q + "stiffness", a.stiffness);
  }
  k.put_word(p + "wrench", c.wrench);
  k.put(p + "posture_frequency_rad_s", c.posture_frequency_rad_s);
  k.put(p + "posture_damping_ratio", c.posture_damping_ratio);
  k.put(p + "max_apparent_mass_kg", c.max_apparent_mass_kg);
  k.put(p + "characteristic_length_m", c.characteristic_length_m);
  k.put(p + "force_bandwidth_rad_s", c.force_bandwidth_rad_s);
  k.put(p + "force_offset_limit_m", c.force_offset_limit_m);
  k.put(p + "force_offset_rate_m_s", c.force_offset_rate_m_s);
  k.put(p + "gain_ramp_s", c.gain_ramp_s);
}

}  // namespace

std::uint64_t fnv1a_64(std::string_view bytes) noexcept {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string canonical_text(const Config& c) {
  Canonical k;
  k.put_word("clock", c.clock);
  k.put("rt.period_us", c.rt.period_us);
  k.put("rt.shift_us", c.rt.shift_us);
  k.put("rt.priority", c.rt.priority);
  k.put("rt.cpu", c.rt.cpu);
  k.put("rt.lock_memory", c.rt.lock_memory);
  k.put("rt.enforce", c.rt.enforce);
  k.put("rt.overrun_limit", c.rt.overrun_limit);
  k.put("rt.stack_prefault_kib", c.rt.stack_prefault_kib);
  k.put("rt.ready_after_cycles", c.rt.ready_after_cycles);
  k.put("rt.test_stall_after_cycles", c.rt.test_stall_after_cycles);
  k.put_string("log.level", c.log.level);
  k.put("log.status_interval_s", c.log.status_interval_s);
  k.put("axes.size", static_cast<std::int64_t>(c.axes.size()));
  for (std::size_t i = 0; i < c.axes.size(); ++i) {
    const AxisConfig& a = c.axes[i];
    const std::string p = at("axes", i) + ".";
    k.put_string(p + "name", a.name);
    k.put(p + "torque_limit_nm", a.torque_limit_nm);
    k.put(p + "velocity_limit_rad_s", a.velocity_limit_rad_s);
    k.put(p + "acceleration_limit_rad_s2", a.acceleration_limit_rad_s2);
    k.put(p + "jerk_limit_rad_s3", a.jerk_limit_rad_s3);
    k.put(p + "position_min_rad", a.position_min_rad);
    k.put(p + "position_max_rad", a.position_max_rad);
    k.put(p + "following_error_limit_rad", a.following_error_limit_rad);
    k.put(p + "following_error_velocity_gain_s", a.following_error_velocity_gain_s);
    k.put(p + "velocity_fault_rad_s", a.velocity_fault_rad_s);
    k.put(p + "drive_rated_torque_nm", a.drive_rated_torque_nm);
    k.put(p + "encoder_counts_per_rev", a.encoder_counts_per_rev);
    k.put(p + "inertia_kgm2", a.inertia_kgm2);
    k.put(p + "initial_position_rad", a.initial_position_rad);
    k.put(p + "can.node_id", a.can.node_id);
    k.put_word(p + "can.mode", a.can.mode);
    k.put(p + "can.gear_ratio", a.can.gear_ratio);
    k.put(p + "can.rated_torque_mnm", a.can.rated_torque_mnm);
    k.put(p + "can.heartbeat_producer_ms", a.can.heartbeat_producer_ms);
    k.put(p + "can.heartbeat_consumer_ms", a.can.heartbeat_consumer_ms);
    k.put(p + "can.abort_connection_option", a.can.abort_connection_option);
    for (const auto* pdos : {&a.can.rpdos, &a.can.tpdos}) {
      const std::string key = p + (pdos == &a.can.rpdos ? "can.rpdos" : "can.tpdos");
      k.put(key + ".size", static_cast<std::int64_t>(pdos->size()));
      for (std::size_t j = 0; j < pdos->size(); ++j) {
        for (std::size_t o = 0; o < (*pdos)[j].size(); ++o) {
          for (std::size_t v = 0; v < (*pdos)[j][o].size(); ++v) {
            k.put(at(at(at(key, j), o), v), (*pdos)[j][o][v]);
          }
        }
      }
    }
    k.put(p + "ethercat.position", a.ethercat.position);
    k.put(p + "ethercat.vendor_id", a.ethercat.vendor_id);
    k.put(p + "ethercat.product_code", a.ethercat.product_code);
    k.put_word(p + "ethercat.mode", a.ethercat.mode);
    k.put(p + "ethercat.gear_ratio", a.ethercat.gear_ratio);
    k.put(p + "ethercat.rated_torque_mnm", a.ethercat.rated_torque_mnm);
    for (const auto* objects : {&a.ethercat.rx_objects, &a.ethercat.tx_objects}) {
      const std::string key = p + (objects == &a.ethercat.rx_objects ? "ethercat.rx_objects" : "ethercat.tx_objects");
      k.put(key + ".size", static_cast<std::int64_t>(objects->size()));
      for (std::size_t j = 0; j < objects->size(); ++j) {
        for (std::size_t v = 0; v < (*objects)[j].size(); ++v) k.put(at(at(key, j), v), (*objects)[j][v]);
      }
    }
    k.put(p + "friction.coulomb_nm", a.friction.coulomb_nm);
    k.put(p + "friction.static_nm", a.friction.static_nm);
    k.put(p + "friction.stribeck_velocity_rad_s", a.friction.stribeck_velocity_rad_s);
    k.put(p + "friction.viscous_nm_s", a.friction.viscous_nm_s);
  }
  k.put("buses.size", static_cast<std::int64_t>(c.buses.size()));
  for (std::size_t i = 0; i < c.buses.size(); ++i) {
    const BusConfig& b = c.buses[i];
    const std::string p = at("buses", i) + ".";
    k.put_string(p + "name", b.name);
    k.put_word(p + "backend", b.backend);
    k.put_word(p + "plant", b.plant);
    k.put(p + "substeps", b.substeps);
    k.put(p + "sync_period_us", b.sync_period_us);
    k.put_string(p + "robot", b.robot);
    k.put(p + "joint_stiffness_nm_rad", b.joint_stiffness_nm_rad);
    k.put_string(p + "interface", b.interface);
    k.put(p + "bitrate_bps", b.bitrate_bps);
    k.put(p + "master_heartbeat_ms", b.master_heartbeat_ms);
    k.put(p + "drive_consumer_time_ms", b.drive_consumer_time_ms);
    k.put(p + "boot_timeout_ms", b.boot_timeout_ms);
    k.put(p + "stale_after_cycles", b.stale_after_cycles);
    k.put(p + "frame_error_limit", b.frame_error_limit);
    k.put(p + "sync0_shift_us", b.sync0_shift_us);
    k.put(p + "lost_frame_limit", b.lost_frame_limit);
    k.put(p + "wkc_error_limit", b.wkc_error_limit);
    k.put(p + "watchdog_ms", b.watchdog_ms);
    k.put_names(p + "axes", b.axes);
    // Only a bus with an environment states one, so the text of every other config is unchanged.
    if (b.environment.enabled) put_environment(k, p + "environment.", b.environment);
  }
  k.put("groups.size", static_cast<std::int64_t>(c.groups.size()));
  for (std::size_t i = 0; i < c.groups.size(); ++i) {
    const GroupConfig& g = c.groups[i];
    const std::string p = at("groups", i) + ".";
    k.put_string(p + "name", g.name);
    k.put_names(p + "axes", g.axes);
    k.put_word(p + "law", g.law);
    k.put(p + "velocity_filter_hz", g.velocity_filter_hz);
    k.put_word(p + "pid.anti_windup", g.pid.anti_windup);
    k.put(p + "pid.gravity_feedforward", g.pid.gravity_feedforward);
    k.put(p + "pid.gains.size", static_cast<std::int64_t>(g.pid.gains.size()));
    for (std::size_t j = 0; j < g.pid.gains.size(); ++j) {
      const std::string q = at(p + "pid.gains", j) + ".";
      k.put(q + "kp", g.pid.gains[j].kp);
      k.put(q + "ki", g.pid.gains[j].ki);
      k.put(q + "kd", g.pid.gains[j].kd);
      k.put(q + "kaw", g.pid.gains[j].kaw);
    }
    k.put(p + "friction_feedforward", g.friction_feedforward);
    k.put_string(p + "model", g.model);
    k.put(p + "ctc.gains.size", static_cast<std::int64_t>(g.ctc.gains.size()));
    for (std::size_t j = 0; j < g.ctc.gains.size(); ++j) {
      const std::string q = at(p + "ctc.gains", j) + ".";
      k.put(q + "natural_frequency_rad_s", g.ctc.gains[j].natural_frequency_rad_s);
      k.put(q + "damping_ratio", g.ctc.gains[j].damping_ratio);
    }
    const auto put_passivity = [&k](const std::string& key, const std::vector<PassivityGainsConfig>& gains) {
      k.put(key + ".size", static_cast<std::int64_t>(gains.size()));
      for (std::size_t j = 0; j < gains.size(); ++j) {
        const std::string q = at(key, j) + ".";
        k.put(q + "lambda_rad_s", gains[j].lambda_rad_s);
        k.put(q + "k_nm_s", gains[j].k_nm_s);
      }
    };
    put_passivity(p + "robust_ctc.gains", g.robust_ctc.gains);
    k.put(p + "robust_ctc.rho", g.robust_ctc.rho);
    k.put(p + "robust_ctc.epsilon", g.robust_ctc.epsilon);
    put_passivity(p + "adaptive_ctc.gains", g.adaptive_ctc.gains);
    k.put(p + "adaptive_ctc.adaptation_gain", g.adaptive_ctc.adaptation_gain);
    k.put(p + "adaptive_ctc.torque_scale", g.adaptive_ctc.torque_scale);
    k.put(p + "adaptive_ctc.constant_bias", g.adaptive_ctc.constant_bias);
    if (g.impedance.enabled) put_impedance(k, p + "impedance.", g.impedance);
    // Only when given, so that the configs without them keep their hashes.
    if (!g.feedforward.empty()) k.put_string(p + "feedforward", g.feedforward);
    if (g.compliant_force.enabled) {
      k.put(p + "compliant_force.object_stiffness_n_m", g.compliant_force.object_stiffness_n_m);
      k.put(p + "compliant_force.impact_fraction", g.compliant_force.impact_fraction);
      k.put(p + "compliant_force.end_effector_feedforward", g.compliant_force.end_effector_feedforward);
    }
  }
  const DdsConfig& d = c.dds;
  k.put("dds.enabled", d.enabled);
  k.put("dds.domain_id", d.domain_id);
  k.put_string("dds.participant_name", d.participant_name);
  k.put("dds.shared_memory", d.shared_memory);
  k.put_names("dds.udp_interfaces", d.udp_interfaces);
  k.put_names("dds.initial_peers", d.initial_peers);
  k.put("dds.state_decimation", d.state_decimation);
  k.put("dds.state_batch", d.state_batch);
  k.put("dds.joint_states_rate_hz", d.joint_states_rate_hz);
  k.put("dds.stats_rate_hz", d.stats_rate_hz);
  k.put_string("dds.frame_id", d.frame_id);
  k.put("dds.security.enabled", d.security.enabled);
  k.put_string("dds.security.pki_dir", d.security.pki_dir);
  k.put_string("dds.security.identity", d.security.identity);
  const ProgramConfig& pr = c.program;
  k.put("program.enabled", pr.enabled);
  k.put_string("program.group", pr.group);
  k.put("program.auto_enable", pr.auto_enable);
  k.put("program.waypoints.size", static_cast<std::int64_t>(pr.waypoints.size()));
  for (std::size_t i = 0; i < pr.waypoints.size(); ++i) {
    const std::string p = at("program.waypoints", i);
    k.put(p + ".size", static_cast<std::int64_t>(pr.waypoints[i].size()));
    for (std::size_t j = 0; j < pr.waypoints[i].size(); ++j) k.put(at(p, j), pr.waypoints[i][j]);
  }
  // Only a program with a circle states one, so the text of every other config is unchanged.
  if (pr.circle.enabled) {
    const CircleConfig& cc = pr.circle;
    for (std::size_t j = 0; j < cc.centre_m.size(); ++j) k.put(at("program.circle.centre_m", j), cc.centre_m[j]);
    k.put("program.circle.radius_m", cc.radius_m);
    for (std::size_t j = 0; j < cc.normal.size(); ++j) k.put(at("program.circle.normal", j), cc.normal[j]);
    for (std::size_t j = 0; j < cc.start_direction.size(); ++j) {
      k.put(at("program.circle.start_direction", j), cc.start_direction[j]);
    }
    k.put_word("program.circle.time_law", cc.time_law);
    k.put("program.circle.duration_s", cc.duration_s);
    k.put("program.circle.speed_m_s", cc.speed_m_s);
    k.put("program.circle.acceleration_m_s2", cc.acceleration_m_s2);
  }
  k.put("program.move_time_s", pr.move_time_s);
  k.put("program.dwell_s", pr.dwell_s);
  k.put("program.repeat", pr.repeat);
  k.put("recorder.cycles", c.recorder.cycles);
  k.put_string("recorder.directory", c.recorder.directory);
  k.put_string("estop.input_file", c.estop.input_file);
  return k.take();
}

std::string config_hash(const Config& config) {
  const std::uint64_t h = fnv1a_64(canonical_text(config));
  std::array<char, 17> hex{};
  static constexpr char kDigits[] = "0123456789abcdef";
  for (int i = 15; i >= 0; --i) {
    hex[static_cast<std::size_t>(i)] = kDigits[(h >> (4 * (15 - i))) & 0xF];
  }
  return std::string(hex.data(), 16);
}

}  // namespace motion::config
