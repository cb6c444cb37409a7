// Delta-3 robot files: the shipped file loads into the robot it describes; impossible robots
// and malformed files are refused at the line and column of the value at fault.
#include <gtest/gtest.h>

#include <string>

#include "control/io/delta3_loader.hpp"
#include "control/models/model_error.hpp"

namespace motion::control {
namespace {

const char* const kValid =
    "kind: delta3\n"                    // 1
    "base_radius_m: 0.2\n"              // 2
    "platform_radius_m: 0.02\n"         // 3
    "upper_arm_m: 0.2\n"                // 4
    "forearm_m: 0.6\n"                  // 5
    "upper_arm_mass_kg: 0.15\n"         // 6
    "upper_arm_com_m: 0.15\n"           // 7
    "upper_arm_inertia_kgm2: 0.003375\n"  // 8
    "forearm_mass_kg: 0.05\n"           // 9
    "platform_mass_kg: 0.1\n"           // 10
    "effort_limit_nm: 3.0\n";           // 11

/// kValid with line `line` (1-based) replaced.
std::string with_line(int line, const std::string& text) {
  std::string out;
  std::string src = kValid;
  int n = 1;
  std::size_t start = 0;
  while (start < src.size()) {
    const std::size_t end = src.find('\n', start);
    out += n == line ? text : src.substr(start, end - start);
    out += '\n';
    start = end + 1;
    ++n;
  }
  return out;
}

std::string error_of(const std::string& text) {
  try {
    load_delta3_robot_string(text, "robot.yaml");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(Delta3Loader, TheShippedRobotFileLoads) {
  const Delta3Robot r = load_delta3_robot(std::string(MOTION_ROBOTS_DIR) + "/delta3.yaml");
  EXPECT_EQ(r.name, "report_delta");
  EXPECT_DOUBLE_EQ(r.geometry.forearm_m, 0.6);
  EXPECT_DOUBLE_EQ(r.inertia.upper_arm_inertia_kgm2, 0.15 * 0.15 * 0.15);
  EXPECT_DOUBLE_EQ(r.joint_friction.viscous_nm_s, 0.1);
  EXPECT_GT(r.effort_limit_nm, 0.0);
}

TEST(Delta3Loader, AMinimalFileTakesTheDefaultsItDoesNotName) {
  const Delta3Robot r = load_delta3_robot_string(kValid, "robot.yaml");
  EXPECT_DOUBLE_EQ(r.inertia.payload_kg, 0.0);
  EXPECT_DOUBLE_EQ(r.inertia.forearm_elbow_share, 0.5);
  EXPECT_DOUBLE_EQ(r.joint_friction.viscous_nm_s, 0.0);
}

TEST(Delta3Loader, AForearmTooShortToAssembleIsRefusedAtItsLine) {
  const std::string e = error_of(with_line(5, "forearm_m: 0.3"));
  EXPECT_EQ(e.rfind("robot.yaml:5:12: forearm_m: must exceed", 0), 0U) << e;
}

TEST(Delta3Loader, NegativeLengthsAreRefusedAtTheirLine) {
  EXPECT_EQ(error_of(with_line(4, "upper_arm_m: -0.2")).rfind("robot.yaml:4:14: upper_arm_m: must be positive", 0), 0U);
  EXPECT_EQ(error_of(with_line(3, "platform_radius_m: -0.01")).rfind("robot.yaml:3:20: platform_radius_m", 0), 0U);
}

TEST(Delta3Loader, NaNIsRefusedAtItsLine) {
  const std::string e = error_of(with_line(2, "base_radius_m: .nan"));
  EXPECT_EQ(e.rfind("robot.yaml:2:16: base_radius_m: must be finite", 0), 0U) << e;
}

TEST(Delta3Loader, AnInertiaBelowItsMassAtItsCentreIsRefused) {
  const std::string e = error_of(with_line(8, "upper_arm_inertia_kgm2: 0.001"));
  EXPECT_EQ(e.rfind("robot.yaml:8:25: upper_arm_inertia_kgm2: must be at least", 0), 0U) << e;
}

TEST(Delta3Loader, MalformedFilesNameTheirLine) {
  EXPECT_EQ(error_of(with_line(1, "kind: serial")).rfind("robot.yaml:1:7: kind: expected 'delta3'", 0), 0U);
  EXPECT_EQ(error_of(with_line(6, "upper_arm_mass: 0.15")).rfind("robot.yaml:6:1: delta3 robot: unknown key", 0), 0U);
  EXPECT_EQ(error_of(with_line(9, "forearm_mass_kg: heavy")).rfind("robot.yaml:9:18: forearm_mass_kg: expected a number", 0),
            0U);
  EXPECT_NE(error_of(with_line(11, "# effort_limit_nm removed")).find("missing key 'effort_limit_nm'"), std::string::npos);
  EXPECT_EQ(error_of("kind: [delta3\n").rfind("robot.yaml:", 0), 0U);
  EXPECT_THROW(load_delta3_robot("/nonexistent/delta3.yaml"), ModelError);
}

}  // namespace
}  // namespace motion::control
