// The Cartesian impedance's config refusals, at the line and column of the key at fault: a
// non-positive or non-finite M_d, B_d or K_d (the reader's), a target too fast for the configured
// period (the law's own rule, control::check_axis: ρ·T ≤ 0.1, ρ = max(√(K/M), B/M)), a task
// axis the robot has left out or lacks, the law's other rules, and a bus environment the contact
// model or the sensor refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config/loader.hpp"
#include "control/laws/impedance_params.hpp"
#include "tests/unit/config/config_test_support.hpp"
#include "tests/unit/daemon/config_check_errors.hpp"

namespace motion::daemon {
namespace {

using config::test::locate;
using config::test::locate_after;
using config::test::read_text;
using config::test::replace_once;

// Named inside config/examples, so the example's relative robot path resolves as it does there.
const std::string kName = MOTION_CONFIG_SOURCE_DIR "/examples/t.yaml";

std::string example() { return read_text(MOTION_CONFIG_SOURCE_DIR "/examples/ur5_impedance.yaml"); }

std::vector<config::ConfigError> errors_of(const std::string& yaml) { return test::config_errors(yaml, kName); }

/// Exactly one error, for `key`, at `where`, whose reason holds `part`.
void expect_one(const std::string& yaml, const std::string& key, config::test::Place where, const std::string& part) {
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].file, kName);
  EXPECT_EQ(errors[0].key, key) << errors[0].to_string();
  EXPECT_EQ(errors[0].line, where.line) << errors[0].to_string();
  EXPECT_EQ(errors[0].column, where.column) << errors[0].to_string();
  EXPECT_NE(errors[0].reason.find(part), std::string::npos) << errors[0].reason;
}

const std::string kZ = "z: {inertia: 3.0, damping: 108.4, stiffness: 2000.0}";

TEST(ImpedanceConfigCheck, TheExampleIsValid) {
  EXPECT_TRUE(errors_of(example()).empty()) << config::test::dump(errors_of(example()));
}

TEST(ImpedanceConfigCheck, TheExampleKeepsTheRuleWithRoom) {
  // The example's own figures against the rule, so the refusals below are about the edits.
  const control::ImpedanceAxis z{3.0, 108.4, 2000.0};
  EXPECT_EQ(control::check_axis(z, 1e-3), control::ImpedanceCheck::kOk);
  EXPECT_LT(control::fastest_pole_bound_rad_s(z) * 1e-3, 0.5 * control::kMaxPoleTimesPeriod);
}

TEST(ImpedanceConfigCheck, AStiffnessTooFastForThePeriodIsRefusedAtTheStiffness) {
  // sqrt(2e6 / 3) = 816 rad/s: rho*T = 0.82 at 1 ms.
  const std::string yaml = replace_once(example(), kZ, "z: {inertia: 3.0, damping: 108.4, stiffness: 2000000.0}");
  expect_one(yaml, "groups[0].impedance.z.stiffness", locate(yaml, "2000000.0"), "rho*T = 0.8");
}

TEST(ImpedanceConfigCheck, ADampingTooFastForThePeriodIsRefusedAtTheDamping) {
  // B/M = 1000 / 3 = 333 rad/s above sqrt(K/M) = 25.8: rho*T = 0.33.
  const std::string yaml = replace_once(example(), kZ, "z: {inertia: 3.0, damping: 1000.0, stiffness: 2000.0}");
  expect_one(yaml, "groups[0].impedance.z.damping", locate(yaml, "1000.0, stiffness"), "rho*T = 0.33");
}

TEST(ImpedanceConfigCheck, TheSameTargetIsRefusedAtALongerPeriod) {
  // rho = B/M = 36.1 rad/s on x, y, z (44 on the rotations): rho*T = 0.036 at 1 ms, 0.108 at
  // 3 ms. Every axis then fails; the first reported is x's damping (B/M sets rho on each). The
  // sensor's filter comes below the Nyquist frequency of the longer period.
  const std::string yaml =
      replace_once(replace_once(example(), "period_us: 1000", "period_us: 3000"), "cutoff_hz: 200.0", "cutoff_hz: 100.0");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 6u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "groups[0].impedance.x.damping");
  EXPECT_EQ(errors[0].line, locate_after(yaml, "damping: ").line);
  EXPECT_EQ(errors[0].column, locate_after(yaml, "damping: ").column);
  EXPECT_NE(errors[0].reason.find("period 0.003 s"), std::string::npos) << errors[0].reason;
}

TEST(ImpedanceConfigCheck, ANonPositiveInertiaIsRefusedAtItsValue) {
  const std::string yaml = replace_once(example(), kZ, "z: {inertia: 0.0, damping: 108.4, stiffness: 2000.0}");
  expect_one(yaml, "groups[0].impedance.z.inertia", locate(yaml, "0.0, damping: 108.4, stiffness: 2000.0}"), "> 0");
}

TEST(ImpedanceConfigCheck, ANegativeStiffnessIsRefusedAtItsValue) {
  const std::string yaml = replace_once(example(), kZ, "z: {inertia: 3.0, damping: 108.4, stiffness: -2000.0}");
  expect_one(yaml, "groups[0].impedance.z.stiffness", locate(yaml, "-2000.0"), "> 0");
}

TEST(ImpedanceConfigCheck, ANanDampingIsRefusedAtItsValue) {
  const std::string yaml = replace_once(example(), kZ, "z: {inertia: 3.0, damping: .nan, stiffness: 2000.0}");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "groups[0].impedance.z.damping");
  EXPECT_EQ(errors[0].line, locate(yaml, ".nan").line);
  EXPECT_EQ(errors[0].column, locate(yaml, ".nan").column);
}

TEST(ImpedanceConfigCheck, ARotationAxisLeftOutOfTheArmsTaskIsRefusedAtTheSection) {
  const std::string yaml = replace_once(example(), "      rz: {inertia: 0.05, damping: 2.2, stiffness: 50.0}\n", "");
  // The section's map starts at its first key, x.
  expect_one(yaml, "groups[0].impedance", locate(yaml, "x: {inertia"), "axis rz is missing");
}

TEST(ImpedanceConfigCheck, AForceLoopFasterThanAFifthOfTheImpedanceIsRefusedAtItsBandwidth) {
  // wn = sqrt(2000 / 3) = 25.8 rad/s: the force loop may have at most 5.16 rad/s.
  const std::string yaml = replace_once(example(), "force_bandwidth_rad_s: 2.0", "force_bandwidth_rad_s: 6.0");
  expect_one(yaml, "groups[0].impedance.force_bandwidth_rad_s", locate_after(yaml, "force_bandwidth_rad_s: "),
             "wn/5");
}

TEST(ImpedanceConfigCheck, ASensedWrenchWithoutASensorIsRefusedAtTheWrench) {
  std::string yaml = example();
  const auto from = yaml.find("      sensor:\n");
  const auto to = yaml.find("groups:\n");
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  yaml.erase(from, to - from);
  expect_one(yaml, "groups[0].impedance.wrench", locate_after(yaml, "wrench: "), "force/torque sensor");
  // Without a sensor the passive form runs: accepted.
  const std::string unsensed = replace_once(yaml, "wrench: sensor", "wrench: none");
  EXPECT_TRUE(errors_of(unsensed).empty()) << config::test::dump(errors_of(unsensed));
}

TEST(ImpedanceConfigCheck, ATableWithoutANormalIsRefusedAtTheNormal) {
  const std::string yaml = replace_once(example(), "normal: [0.0, 0.0, 1.0]", "normal: [0.0, 0.0, 0.0]");
  expect_one(yaml, "buses[0].environment.planes[0].normal", locate_after(yaml, "normal: "), "non-zero");
}

TEST(ImpedanceConfigCheck, ASensorFilterAboveNyquistIsRefusedAtItsCutoff) {
  // 1 kHz samples: Nyquist is 500 Hz.
  const std::string yaml = replace_once(example(), "cutoff_hz: 200.0", "cutoff_hz: 600.0");
  expect_one(yaml, "buses[0].environment.sensor.cutoff_hz", locate_after(yaml, "cutoff_hz: "), "Nyquist");
}

/// The delta-3 example under the impedance without a sensor (the passive form), its three
/// translation axes at zeta = 0.7 (B = 2 zeta sqrt(K M)); `extra` adds lines to the section.
std::string delta_impedance(const std::string& extra = "") {
  std::string yaml = read_text(MOTION_CONFIG_SOURCE_DIR "/examples/delta_circle.yaml");
  yaml = replace_once(yaml, "    law: ctc\n", "    law: impedance\n");
  return replace_once(yaml, "program:\n",
                      "    impedance:\n"
                      "      x: {inertia: 1.0, damping: 31.3, stiffness: 500.0}\n"
                      "      y: {inertia: 1.0, damping: 31.3, stiffness: 500.0}\n"
                      "      z: {inertia: 1.0, damping: 31.3, stiffness: 500.0}\n"
                      "      wrench: none\n" +
                          extra + "program:\n");
}

TEST(ImpedanceConfigCheck, TheDeltaTakesTheImpedanceOnItsThreeTranslations) {
  const std::string yaml = delta_impedance();
  EXPECT_TRUE(errors_of(yaml).empty()) << config::test::dump(errors_of(yaml));
}

TEST(ImpedanceConfigCheck, ARotationAxisOnTheDeltaIsRefusedAtIt) {
  const std::string yaml = delta_impedance("      rz: {inertia: 0.05, damping: 2.2, stiffness: 50.0}\n");
  expect_one(yaml, "groups[0].impedance.rz", locate(yaml, "{inertia: 0.05"), "does not turn");
}

}  // namespace
}  // namespace motion::daemon
