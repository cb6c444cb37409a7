// The embedded default loads, and it carries exactly the values motiond.yaml states: checked
// against an independent parse of the file with plain yaml-cpp conversions.

#include <yaml-cpp/yaml.h>

#include <map>
#include <utility>

#include "config/hash.hpp"
#include "config_test_support.hpp"

namespace motion::config {
namespace {

using test::default_path;
using test::read_text;

TEST(EmbeddedDefault, IsTheSourceFileByteForByte) {
  const std::string on_disk = read_text(default_path());
  ASSERT_FALSE(on_disk.empty());
  EXPECT_EQ(embedded_default_yaml(), on_disk);
}

TEST(EmbeddedDefault, LoadsWithoutErrors) {
  Config c;
  ASSERT_NO_THROW(c = load_embedded_default());
  EXPECT_EQ(c.source, kEmbeddedSourceName);
}

double num(const YAML::Node& n) { return n.as<double>(); }

TEST(EmbeddedDefault, EveryFieldEqualsTheYaml) {
  const YAML::Node y = YAML::LoadFile(default_path());
  const Config c = load_embedded_default();

  EXPECT_EQ(word_of(c.clock), y["clock"].as<std::string>());
  const YAML::Node rt = y["rt"];
  EXPECT_EQ(c.rt.period_us, rt["period_us"].as<std::int64_t>());
  EXPECT_EQ(c.rt.shift_us, rt["shift_us"].as<std::int64_t>());
  EXPECT_EQ(c.rt.priority, rt["priority"].as<int>());
  EXPECT_EQ(c.rt.cpu, rt["cpu"].as<int>());
  EXPECT_EQ(c.rt.lock_memory, rt["lock_memory"].as<bool>());
  EXPECT_EQ(c.rt.enforce, rt["enforce"].as<bool>());
  EXPECT_EQ(c.rt.overrun_limit, rt["overrun_limit"].as<int>());
  EXPECT_EQ(c.rt.stack_prefault_kib, rt["stack_prefault_kib"].as<int>());
  EXPECT_EQ(c.log.level, y["log"]["level"].as<std::string>());
  EXPECT_EQ(c.log.status_interval_s, num(y["log"]["status_interval_s"]));

  ASSERT_EQ(c.axes.size(), y["axes"].size());
  for (std::size_t i = 0; i < c.axes.size(); ++i) {
    const YAML::Node a = y["axes"][i];
    const AxisConfig& ca = c.axes[i];
    EXPECT_EQ(ca.name, a["name"].as<std::string>());
    EXPECT_EQ(ca.torque_limit_nm, num(a["torque_limit_nm"]));
    EXPECT_EQ(ca.velocity_limit_rad_s, num(a["velocity_limit_rad_s"]));
    EXPECT_EQ(ca.acceleration_limit_rad_s2, num(a["acceleration_limit_rad_s2"]));
    EXPECT_EQ(ca.jerk_limit_rad_s3, num(a["jerk_limit_rad_s3"]));
    EXPECT_EQ(ca.position_min_rad, num(a["position_min_rad"]));
    EXPECT_EQ(ca.position_max_rad, num(a["position_max_rad"]));
    EXPECT_EQ(ca.following_error_limit_rad, num(a["following_error_limit_rad"]));
    EXPECT_EQ(ca.encoder_counts_per_rev, num(a["encoder_counts_per_rev"]));
    EXPECT_EQ(ca.initial_position_rad, num(a["initial_position_rad"]));
    const YAML::Node f = a["friction"];
    EXPECT_EQ(ca.friction.coulomb_nm, num(f["coulomb_nm"]));
    EXPECT_EQ(ca.friction.static_nm, num(f["static_nm"]));
    EXPECT_EQ(ca.friction.stribeck_velocity_rad_s, num(f["stribeck_velocity_rad_s"]));
    EXPECT_EQ(ca.friction.viscous_nm_s, num(f["viscous_nm_s"]));
  }

  ASSERT_EQ(c.buses.size(), y["buses"].size());
  for (std::size_t i = 0; i < c.buses.size(); ++i) {
    const YAML::Node b = y["buses"][i];
    EXPECT_EQ(c.buses[i].name, b["name"].as<std::string>());
    EXPECT_EQ(word_of(c.buses[i].backend), b["backend"].as<std::string>());
    EXPECT_EQ(word_of(c.buses[i].plant), b["plant"].as<std::string>());
    EXPECT_EQ(c.buses[i].substeps, b["substeps"].as<int>());
    EXPECT_EQ(c.buses[i].axes, b["axes"].as<std::vector<std::string>>());
  }

  ASSERT_EQ(c.groups.size(), y["groups"].size());
  for (std::size_t i = 0; i < c.groups.size(); ++i) {
    const YAML::Node g = y["groups"][i];
    const GroupConfig& cg = c.groups[i];
    EXPECT_EQ(cg.name, g["name"].as<std::string>());
    EXPECT_EQ(cg.axes, g["axes"].as<std::vector<std::string>>());
    EXPECT_EQ(word_of(cg.law), g["law"].as<std::string>());
    EXPECT_EQ(cg.velocity_filter_hz, num(g["velocity_filter_hz"]));
    EXPECT_EQ(word_of(cg.pid.anti_windup), g["pid"]["anti_windup"].as<std::string>());
    EXPECT_EQ(cg.pid.gravity_feedforward, g["pid"]["gravity_feedforward"].as<bool>());
    const YAML::Node gains = g["pid"]["gains"];
    ASSERT_EQ(cg.pid.gains.size(), gains.size());
    for (std::size_t j = 0; j < gains.size(); ++j) {
      EXPECT_EQ(cg.pid.gains[j].kp, num(gains[j]["kp"]));
      EXPECT_EQ(cg.pid.gains[j].ki, num(gains[j]["ki"]));
      EXPECT_EQ(cg.pid.gains[j].kd, num(gains[j]["kd"]));
      // kaw is not stated in the default: it keeps the struct's default.
      EXPECT_FALSE(gains[j]["kaw"].IsDefined());
      EXPECT_EQ(cg.pid.gains[j].kaw, PidGainsConfig{}.kaw);
    }
  }

  const YAML::Node p = y["program"];
  EXPECT_EQ(c.program.enabled, p["enabled"].as<bool>());
  EXPECT_EQ(c.program.group, p["group"].as<std::string>());
  EXPECT_EQ(c.program.auto_enable, p["auto_enable"].as<bool>());
  EXPECT_EQ(c.program.waypoints, p["waypoints"].as<std::vector<std::vector<double>>>());
  EXPECT_EQ(c.program.move_time_s, num(p["move_time_s"]));
  EXPECT_EQ(c.program.dwell_s, num(p["dwell_s"]));
  EXPECT_EQ(c.program.repeat, p["repeat"].as<bool>());
}

/// Every scalar leaf of a YAML tree as path → text, with the loader's path spelling.
void flatten(const YAML::Node& n, const std::string& path,
             std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      flatten(kv.second, path.empty() ? key : path + "." + key, out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      flatten(n[i], path + "[" + std::to_string(i) + "]", out);
    }
  } else {
    out[path] = n.Scalar();
  }
}

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// canonical_text() back into path → value, strings without their length prefix.
std::map<std::string, std::string> parse_canonical(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    std::string value = line.substr(eq + 1);
    const auto colon = value.find(':');
    if (colon != std::string::npos && value.find_first_not_of("0123456789") == colon) {
      value = value.substr(colon + 1);
    }
    out[line.substr(0, eq)] = value;
  }
  return out;
}

/// The generic form of the check above: no key stated in the file is missing from, or
/// different in, the loaded values. A key added to the YAML but not to the loader fails here.
void expect_every_stated_value_loaded(const std::string& yaml_text, const Config& c) {
  std::map<std::string, std::string> stated;
  flatten(YAML::Load(yaml_text), "", stated);
  const auto loaded = parse_canonical(canonical_text(c));
  ASSERT_FALSE(stated.empty());
  for (const auto& [path, text] : stated) {
    const auto it = loaded.find(path);
    ASSERT_NE(it, loaded.end()) << path << " is in the YAML but not in the Config";
    const YAML::Node scalar = YAML::Load(text);
    double as_number = 0.0;
    if (text != "true" && text != "false" && YAML::convert<double>::decode(scalar, as_number)) {
      EXPECT_EQ(std::stod(it->second), as_number) << path;
    } else {
      EXPECT_EQ(it->second, text) << path;
    }
  }
}

TEST(EmbeddedDefault, EveryStatedKeyIsLoadedWithItsValue) {
  expect_every_stated_value_loaded(test::default_text(), load_embedded_default());
}

TEST(EveryKey, AFileStatingEveryKeyLoadsWithEveryValue) {
  const std::string path = std::string(MOTION_CONFIG_TEST_DIR) + "/every_key.yaml";
  const std::string text = read_text(path);
  Config c;
  ASSERT_NO_THROW(c = load_file(path));
  EXPECT_EQ(c.source, path);
  expect_every_stated_value_loaded(text, c);

  // And the file really states every key: each canonical leaf is in it.
  std::map<std::string, std::string> stated;
  flatten(YAML::Load(text), "", stated);
  for (const auto& [key, value] : parse_canonical(canonical_text(c))) {
    if (ends_with(key, ".size")) continue;
    EXPECT_EQ(stated.count(key), 1U) << key << " is not stated in every_key.yaml";
  }
}

TEST(EveryKey, EveryValueDiffersFromTheDefault) {
  // So the tests above prove each value is read, not merely defaulted: a Config of the same
  // shape built from the struct defaults differs from the loaded one in every single value.
  const Config c = load_file(std::string(MOTION_CONFIG_TEST_DIR) + "/every_key.yaml");
  Config shape;
  shape.axes.resize(c.axes.size());
  for (std::size_t i = 0; i < c.axes.size(); ++i) {
    for (auto [from, to] : {std::pair{&c.axes[i].can.rpdos, &shape.axes[i].can.rpdos},
                            std::pair{&c.axes[i].can.tpdos, &shape.axes[i].can.tpdos}}) {
      to->resize(from->size());
      for (std::size_t j = 0; j < from->size(); ++j) {
        (*to)[j].resize((*from)[j].size());
        for (std::size_t o = 0; o < (*from)[j].size(); ++o) (*to)[j][o].resize((*from)[j][o].size());
      }
    }
    for (auto [from, to] : {std::pair{&c.axes[i].ethercat.rx_objects, &shape.axes[i].ethercat.rx_objects},
                            std::pair{&c.axes[i].ethercat.tx_objects, &shape.axes[i].ethercat.tx_objects}}) {
      to->resize(from->size());
      for (std::size_t j = 0; j < from->size(); ++j) (*to)[j].resize((*from)[j].size());
    }
  }
  shape.buses.resize(c.buses.size());
  for (std::size_t i = 0; i < c.buses.size(); ++i) {
    shape.buses[i].axes.resize(c.buses[i].axes.size());
    // Stated sections: the same sections of the struct defaults (a plane's point has none).
    EnvironmentConfig& e = shape.buses[i].environment;
    e.enabled = c.buses[i].environment.enabled;
    e.sensor.enabled = c.buses[i].environment.sensor.enabled;
    e.planes.resize(c.buses[i].environment.planes.size());
    for (auto& p : e.planes) p.point_m.assign(3, 0.0);
  }
  shape.groups.resize(c.groups.size());
  for (std::size_t i = 0; i < c.groups.size(); ++i) {
    shape.groups[i].axes.resize(c.groups[i].axes.size());
    shape.groups[i].pid.gains.resize(c.groups[i].pid.gains.size());
    shape.groups[i].ctc.gains.resize(c.groups[i].ctc.gains.size());
    shape.groups[i].robust_ctc.gains.resize(c.groups[i].robust_ctc.gains.size());
    shape.groups[i].adaptive_ctc.gains.resize(c.groups[i].adaptive_ctc.gains.size());
    shape.groups[i].impedance.enabled = c.groups[i].impedance.enabled;
    for (std::size_t k = 0; k < shape.groups[i].impedance.axes.size(); ++k) {
      shape.groups[i].impedance.axes[k].given = c.groups[i].impedance.axes[k].given;
    }
  }
  shape.dds.udp_interfaces.resize(c.dds.udp_interfaces.size());
  shape.dds.initial_peers.resize(c.dds.initial_peers.size());
  shape.program.waypoints.resize(c.program.waypoints.size());
  for (std::size_t i = 0; i < c.program.waypoints.size(); ++i) {
    shape.program.waypoints[i].resize(c.program.waypoints[i].size());
  }
  const auto loaded = parse_canonical(canonical_text(c));
  const auto defaults = parse_canonical(canonical_text(shape));
  ASSERT_EQ(loaded.size(), defaults.size());
  for (const auto& [key, value] : defaults) {
    if (key.find(".size") != std::string::npos) continue;
    if (ends_with(key, ".backend") || ends_with(key, ".plant") || ends_with(key, ".law")) {
      continue;  // a single choice today
    }
    EXPECT_NE(loaded.at(key), value) << key << " equals its default";
  }
}

}  // namespace
}  // namespace motion::config
