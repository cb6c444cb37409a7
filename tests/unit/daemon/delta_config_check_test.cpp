// The delta-3's config refusals, at the line and column of the key at fault: a robot file of
// the wrong kind for its plant (with the robot file's own line), and a program circle that
// leaves the workspace, outruns the axes or belongs to a robot without kinematics.
#include <gtest/gtest.h>

#include <string>

#include "config/loader.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "tests/unit/daemon/config_check_errors.hpp"
#include "tests/unit/config/config_test_support.hpp"

namespace motion::daemon {
namespace {

using config::test::locate;
using config::test::locate_after;
using config::test::read_text;
using config::test::replace_once;

// Named inside config/examples, so the example's relative robot paths resolve as they do there.
const std::string kName = MOTION_CONFIG_SOURCE_DIR "/examples/t.yaml";

std::string example() { return read_text(MOTION_CONFIG_SOURCE_DIR "/examples/delta_circle.yaml"); }
std::string robot_text(const std::string& file) { return read_text(MOTION_CONFIG_SOURCE_DIR "/robots/" + file); }

std::vector<config::ConfigError> errors_of(const std::string& yaml) { return test::config_errors(yaml, kName); }

std::string place(const config::test::Place& p) { return std::to_string(p.line) + ":" + std::to_string(p.column); }

TEST(DeltaConfigCheck, TheExampleIsValid) { EXPECT_TRUE(errors_of(example()).empty()) << config::test::dump(errors_of(example())); }

TEST(DeltaConfigCheck, AChainFileForADeltaPlantIsRefusedAtTheRobotKeyAndTheFilesFirstKey) {
  const std::string yaml = replace_once(example(), "robot: ../robots/delta3.yaml", "robot: ../robots/two_link.yaml");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].file, kName);
  EXPECT_EQ(errors[0].key, "buses[0].robot");
  EXPECT_EQ(errors[0].line, locate_after(yaml, "robot: ").line);
  EXPECT_EQ(errors[0].column, locate_after(yaml, "robot: ").column);
  // The chain file has no kind: refused at its mapping, which starts at its first key.
  const std::string in_file = "two_link.yaml:" + place(locate(robot_text("two_link.yaml"), "name: two_link"));
  EXPECT_NE(errors[0].reason.find(in_file), std::string::npos) << errors[0].reason;
  EXPECT_NE(errors[0].reason.find("kind: delta3"), std::string::npos) << errors[0].reason;
}

TEST(DeltaConfigCheck, ADeltaFileForAChainPlantIsRefusedAtItsKind) {
  const std::string yaml = replace_once(example(), "plant: delta3", "plant: chain");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "buses[0].robot");
  const std::string in_file = "delta3.yaml:" + place(locate_after(robot_text("delta3.yaml"), "kind: "));
  EXPECT_NE(errors[0].reason.find(in_file), std::string::npos) << errors[0].reason;
  EXPECT_NE(errors[0].reason.find("not a serial chain"), std::string::npos) << errors[0].reason;
}

TEST(DeltaConfigCheck, AUrdfForADeltaPlantIsRefused) {
  const std::string yaml = replace_once(example(), "robot: ../robots/delta3.yaml", "robot: ../robots/two_link.urdf");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "buses[0].robot");
  EXPECT_NE(errors[0].reason.find("URDF"), std::string::npos) << errors[0].reason;
}

TEST(DeltaConfigCheck, ACircleOutOfReachIsRefusedAtTheCircle) {
  const std::string yaml = replace_once(example(), "radius_m: 0.1", "radius_m: 0.5");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "program.circle");
  EXPECT_EQ(errors[0].line, locate(yaml, "centre_m:").line);  // the circle's map starts at its first key
  EXPECT_EQ(errors[0].column, locate(yaml, "centre_m:").column);
  EXPECT_NE(errors[0].reason.find("out of reach"), std::string::npos) << errors[0].reason;
}

TEST(DeltaConfigCheck, ACircleAboveTheWorkspaceIsRefusedAtTheCircle) {
  // 0.2 m below the base the forearms (0.6 m) are longer than any elbow's reach to the platform.
  const std::string yaml = replace_once(example(), "centre_m: [0.0, 0.0, -0.6]", "centre_m: [0.0, 0.0, -0.2]");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "program.circle");
  EXPECT_NE(errors[0].reason.find("out of reach"), std::string::npos) << errors[0].reason;
}

TEST(DeltaConfigCheck, ACircleTooFastForTheAxesIsRefusedAtItsDuration) {
  const std::string yaml = replace_once(example(), "duration_s: 6.283185307179586", "duration_s: 0.3");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "program.circle.duration_s");
  EXPECT_EQ(errors[0].line, locate_after(yaml, "duration_s: ").line);
  EXPECT_EQ(errors[0].column, locate_after(yaml, "duration_s: ").column);
  EXPECT_NE(errors[0].reason.find("limit"), std::string::npos) << errors[0].reason;
}

TEST(DeltaConfigCheck, ACircleForARobotWithoutKinematicsIsRefused) {
  std::string yaml(config::embedded_default_yaml());
  const auto from = yaml.find("  waypoints:");
  ASSERT_NE(from, std::string::npos);
  const auto to = yaml.find("\n  move_time_s", from);
  ASSERT_NE(to, std::string::npos);
  yaml.replace(from, to - from, "  circle: {centre_m: [0.5, 0.0, 0.0], radius_m: 0.1, duration_s: 5.0}");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "program.circle");
  EXPECT_EQ(errors[0].line, locate_after(yaml, "circle: ").line);
  EXPECT_NE(errors[0].reason.find("no kinematics"), std::string::npos) << errors[0].reason;
}

TEST(DeltaConfigCheck, AProgramWithWaypointsAndACircleIsRefused) {
  const std::string yaml = replace_once(example(), "  move_time_s: 1.0", "  waypoints: [[0.0, 0.0, 0.0]]\n  move_time_s: 1.0");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "program.waypoints");
  EXPECT_EQ(errors[0].line, locate_after(yaml, "waypoints: ").line);
}

TEST(DeltaConfigCheck, ATrapezoidCircleNeedsItsSpeedAndAcceleration) {
  const std::string yaml = replace_once(example(), "time_law: quintic", "time_law: trapezoid");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 2u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "program.circle.speed_m_s");
  EXPECT_EQ(errors[1].key, "program.circle.acceleration_m_s2");
  EXPECT_EQ(errors[0].line, locate(yaml, "centre_m:").line);  // missing: at the map that lacks it
  const std::string fixed = replace_once(yaml, "duration_s: 6.283185307179586", "speed_m_s: 0.1\n    acceleration_m_s2: 0.2");
  EXPECT_TRUE(errors_of(fixed).empty()) << config::test::dump(errors_of(fixed));
}

}  // namespace
}  // namespace motion::daemon
