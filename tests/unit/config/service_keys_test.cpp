// The service keys of the schema: defaults derived from other keys, ranges, and the
// cross-checks against drive ratings and the SYNC period, each reported at its place.
#include <gtest/gtest.h>

#include <string>

#include "config/hash.hpp"
#include "config/loader.hpp"

namespace motion::config {
namespace {

std::string with(const std::string& from, const std::string& to) {
  std::string yaml(embedded_default_yaml());
  const auto at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  yaml.replace(at, from.size(), to);
  return yaml;
}

std::vector<ConfigError> errors_of(const std::string& yaml) {
  try {
    load_string(yaml, "t.yaml");
  } catch (const ConfigException& e) {
    return e.errors();
  }
  return {};
}

TEST(ServiceKeys, DefaultsFollowTheKeysTheyDeriveFrom) {
  const Config c = load_embedded_default();
  EXPECT_EQ(c.rt.ready_after_cycles, 100);
  EXPECT_EQ(c.rt.test_stall_after_cycles, 0);  // the test hook is off unless asked for
  for (const auto& a : c.axes) {
    EXPECT_DOUBLE_EQ(a.velocity_fault_rad_s, 1.5 * a.velocity_limit_rad_s);
    EXPECT_DOUBLE_EQ(a.drive_rated_torque_nm, a.torque_limit_nm);
    EXPECT_DOUBLE_EQ(a.following_error_velocity_gain_s, 0.0);
  }
  for (const auto& b : c.buses) EXPECT_EQ(b.sync_period_us, c.rt.period_us);
  EXPECT_EQ(c.recorder.cycles, 1000);
  EXPECT_TRUE(c.recorder.directory.empty());
  EXPECT_TRUE(c.estop.input_file.empty());
}

TEST(ServiceKeys, NewKeysAreReadAndChangeTheHash) {
  const Config base = load_embedded_default();
  const Config c = load_string(with("following_error_limit_rad: 0.2\n", "following_error_limit_rad: 0.2\n    following_error_velocity_gain_s: 0.05\n"),
                               "t.yaml");
  EXPECT_DOUBLE_EQ(c.axes[0].following_error_velocity_gain_s, 0.05);
  EXPECT_NE(config_hash(c), config_hash(base));
  const Config r = load_string(std::string(embedded_default_yaml()) + "\nrecorder:\n  cycles: 50\n  directory: /tmp/x\nestop:\n  input_file: /run/estop\n", "t.yaml");
  EXPECT_EQ(r.recorder.cycles, 50);
  EXPECT_EQ(r.recorder.directory, "/tmp/x");
  EXPECT_EQ(r.estop.input_file, "/run/estop");
  EXPECT_NE(config_hash(r), config_hash(base));
}

TEST(ServiceKeys, OverspeedBelowTheVelocityLimitIsRejectedAtItsValue) {
  const auto errors = errors_of(with("velocity_limit_rad_s: 3.0\n", "velocity_limit_rad_s: 3.0\n    velocity_fault_rad_s: 2.0\n"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].key, "axes[0].velocity_fault_rad_s");
  EXPECT_NE(errors[0].reason.find("at least velocity_limit_rad_s (3)"), std::string::npos) << errors[0].reason;
  EXPECT_GT(errors[0].line, 0);
}

TEST(ServiceKeys, RangesOfTheRecorderAndReadiness) {
  EXPECT_EQ(errors_of(std::string(embedded_default_yaml()) + "\nrecorder:\n  cycles: 0\n").at(0).key, "recorder.cycles");
  EXPECT_EQ(errors_of(with("  stack_prefault_kib: 512\n", "  stack_prefault_kib: 512\n  ready_after_cycles: 0\n")).at(0).key,
            "rt.ready_after_cycles");
  EXPECT_EQ(errors_of(with("  stack_prefault_kib: 512\n", "  stack_prefault_kib: 512\n  test_stall_after_cycles: -1\n")).at(0).key,
            "rt.test_stall_after_cycles");
  EXPECT_EQ(errors_of(std::string(embedded_default_yaml()) + "\nestop:\n  input_fil: /x\n").at(0).key, "estop.input_fil");
}

}  // namespace
}  // namespace motion::config
