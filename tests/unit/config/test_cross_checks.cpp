// Checks that span sections, each at the value that breaks it.

#include <cstdio>

#include "config_test_support.hpp"

namespace motion::config {
namespace {

using test::default_text;
using test::errors_of;
using test::expect_single_error;
using test::locate;
using test::locate_after;
using test::Place;
using test::replace_once;

std::string at_text(Place p) {
  return "line " + std::to_string(p.line) + ", column " + std::to_string(p.column);
}

void expect_error(const std::vector<ConfigError>& errors, const std::string& key, Place where,
                  const std::string& reason_part) {
  const ConfigError* e = test::find_error(errors, key);
  ASSERT_NE(e, nullptr) << "no error for " << key << " in\n" << test::dump(errors);
  EXPECT_EQ(e->line, where.line) << e->to_string();
  EXPECT_EQ(e->column, where.column) << e->to_string();
  EXPECT_NE(e->reason.find(reason_part), std::string::npos) << e->to_string();
}

constexpr const char* kBusAxes = "    axes: [shoulder, elbow]\n\ngroups:";
constexpr const char* kGroupAxes = "    axes: [shoulder, elbow]\n    law: pid";

const char* const kWrist =
    "  - name: wrist\n    torque_limit_nm: 10\n    velocity_limit_rad_s: 1\n"
    "    position_min_rad: -1\n    position_max_rad: 1\n\nbuses:";

TEST(CrossCheck, ShiftMustBeBelowThePeriod) {
  const std::string yaml = replace_once(default_text(), "shift_us: 200", "shift_us: 1000");
  expect_single_error(yaml, locate_after(yaml, "shift_us: "), "rt.shift_us",
                      "must be less than rt.period_us (1000), got 1000");
}

TEST(CrossCheck, ShiftDefaultAgainstAStatedPeriodPointsAtTheSection) {
  std::string yaml = replace_once(default_text(), "  shift_us: 200", "");
  yaml = replace_once(yaml, "period_us: 1000", "period_us: 150");
  // shift_us keeps its default 200 >= 150; the section that left it out is the place.
  expect_single_error(yaml, locate(yaml, "period_us: 150"), "rt.shift_us",
                      "must be less than rt.period_us (150), got 200");
}

TEST(CrossCheck, AxisNamesAreUnique) {
  const std::string yaml = replace_once(default_text(), "- name: elbow", "- name: shoulder");
  const auto errors = errors_of(yaml);
  expect_error(errors, "axes[1].name", locate_after(yaml, "- name: ", 1),
               "duplicate axis name 'shoulder'; first defined at " +
                   at_text(locate_after(yaml, "- name: ", 0)));
}

TEST(CrossCheck, BusAxisMustExist) {
  const std::string yaml =
      replace_once(default_text(), kBusAxes, "    axes: [shoulder, elbwo]\n\ngroups:");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 2U) << test::dump(errors);
  expect_error(errors, "buses[0].axes[1]", locate(yaml, "elbwo"),
               "unknown axis 'elbwo'; did you mean 'elbow'?");
  // The axis it meant is now on no bus.
  expect_error(errors, "axes[1].name", locate_after(yaml, "- name: ", 1),
               "axis 'elbow' is on no bus");
}

TEST(CrossCheck, AnAxisIsOnExactlyOneBus) {
  const std::string yaml = replace_once(
      default_text(), kBusAxes,
      "    axes: [shoulder, elbow]\n  - name: sim1\n    axes: [elbow, shoulder]\n\ngroups:");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 2U) << test::dump(errors);
  expect_error(errors, "buses[1].axes[0]", locate(yaml, "elbow, shoulder"),
               "axis 'elbow' is already on bus 'sim0' (" + at_text(locate(yaml, "elbow]")) + ")");
  expect_error(errors, "buses[1].axes[1]", locate(yaml, "shoulder]"), "already on bus 'sim0'");
}

TEST(CrossCheck, AnAxisOnNoBus) {
  const std::string yaml = replace_once(default_text(), "\nbuses:", std::string("\n") + kWrist);
  const auto errors = errors_of(yaml);
  expect_error(errors, "axes[2].name", locate(yaml, "wrist"), "axis 'wrist' is on no bus");
}

TEST(CrossCheck, ThePlantFixesTheAxisCount) {
  const std::string yaml =
      replace_once(default_text(), kBusAxes, "    axes: [shoulder]\n\ngroups:");
  const auto errors = errors_of(yaml);
  expect_error(errors, "buses[0].axes", locate(yaml, "[shoulder]"),
               "plant 'rigid_2link' has 2 joints");
}

TEST(CrossCheck, GroupAxisMustExist) {
  const std::string yaml =
      replace_once(default_text(), kGroupAxes, "    axes: [shoulder, elbo]\n    law: pid");
  expect_single_error(yaml, locate(yaml, "elbo]"), "groups[0].axes[1]",
                      "unknown axis 'elbo'; did you mean 'elbow'?");
}

TEST(CrossCheck, AnAxisIsInAtMostOneGroup) {
  const std::string yaml = replace_once(
      default_text(), "\nprogram:",
      "  - name: second\n    axes: [elbow]\n    pid:\n      gains: [{kp: 1}]\n\nprogram:");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1U) << test::dump(errors);
  expect_error(errors, "groups[1].axes[0]", locate(yaml, "elbow]\n    pid"),
               "axis 'elbow' is already in group 'arm'");
}

TEST(CrossCheck, OneGainSetPerGroupAxis) {
  const std::string yaml =
      replace_once(default_text(), "        - {kp: 225.0, ki: 2250.0, kd: 7.5}\n", "");
  expect_single_error(yaml, locate(yaml, "- {kp: 7987.5"), "groups[0].pid.gains",
                      "has 1 gain set but the group has 2 axes");
}

TEST(CrossCheck, GainCountIsCheckedDespiteABadGain) {
  std::string yaml =
      replace_once(default_text(), "        - {kp: 225.0, ki: 2250.0, kd: 7.5}\n", "");
  yaml = replace_once(yaml, "kd: 266.25}", "kd: -1}");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 2U) << test::dump(errors);
  expect_error(errors, "groups[0].pid.gains[0].kd", locate(yaml, "-1}"), "must be >= 0");
  expect_error(errors, "groups[0].pid.gains", locate(yaml, "- {kp: 7987.5"), "has 1 gain set");
}

TEST(CrossCheck, VelocityFilterBelowNyquist) {
  const std::string yaml =
      replace_once(default_text(), "velocity_filter_hz: 150.0", "velocity_filter_hz: 500");
  expect_single_error(yaml, locate_after(yaml, "velocity_filter_hz: "),
                      "groups[0].velocity_filter_hz", "must be below the Nyquist frequency");
}

TEST(CrossCheck, ProgramGroupMustExist) {
  const std::string yaml = replace_once(default_text(), "group: arm", "group: arms");
  expect_single_error(yaml, locate(yaml, "arms"), "program.group",
                      "unknown group 'arms'; did you mean 'arm'?");
}

TEST(CrossCheck, AWaypointHasOneValuePerGroupAxis) {
  const std::string yaml = replace_once(default_text(), "- [1.0, -1.2]", "- [1.0]");
  expect_single_error(yaml, locate(yaml, "[1.0]"), "program.waypoints[1]",
                      "has 1 values but group 'arm' has 2 axes");
}

TEST(CrossCheck, WaypointsStayWithinPositionLimits) {
  const std::string yaml = replace_once(default_text(), "- [-0.5, 0.8]", "- [-0.5, 3.5]");
  expect_single_error(yaml, locate(yaml, "3.5]"), "program.waypoints[2][1]",
                      "must be within the position limits of axis 'elbow' [-3.2, 3.2], got 3.5");
}

TEST(CrossCheck, AtMostTheProcessImageOfAxes) {
  std::string axes;
  std::string names;
  for (std::size_t i = 0; i <= kMaxAxes; ++i) {
    const std::string name = "j" + std::to_string(i);
    axes += "  - {name: " + name +
            ", torque_limit_nm: 1, velocity_limit_rad_s: 1, position_min_rad: -1, "
            "position_max_rad: 1}\n";
    names += (i == 0 ? "" : ", ") + name;
  }
  const std::string yaml = "axes:\n" + axes + "buses:\n  - {name: b, plant: rigid_2link, axes: [" +
                           names +
                           "]}\ngroups:\n  - {name: g, axes: [j0], pid: {gains: [{kp: 1}]}}\n";
  const auto errors = errors_of(yaml);
  expect_error(errors, "axes", locate(yaml, "- {name: j0"),
               "at most " + std::to_string(kMaxAxes) + " axes are supported, got " +
                   std::to_string(kMaxAxes + 1));
}

/// The embedded default with a program of `count` waypoints, k-th at [k/1000, 0].
std::string program_of(std::size_t count) {
  std::string points;
  for (std::size_t k = 0; k < count; ++k) {
    char point[32];
    std::snprintf(point, sizeof point, "    - [%.3f, 0.0]\n", static_cast<double>(k) / 1000.0);
    points += point;
  }
  return replace_once(default_text(), "    - [0.0, 0.0]\n    - [1.0, -1.2]\n    - [-0.5, 0.8]\n", points);
}

TEST(CrossCheck, AProgramBeyondItsCapacityIsRefusedAtTheFirstWaypointTooMany) {
  // The cycle holds kMaxProgramWaypoints; more would be cut, so the load refuses them.
  const std::string yaml = program_of(1000);
  char first_extra[32];
  std::snprintf(first_extra, sizeof first_extra, "[%.3f, 0.0]", static_cast<double>(kMaxProgramWaypoints) / 1000.0);
  expect_single_error(yaml, locate(yaml, first_extra), "program.waypoints[" + std::to_string(kMaxProgramWaypoints) + "]",
                      "the program holds at most " + std::to_string(kMaxProgramWaypoints) + " waypoints, got 1000");
}

TEST(CrossCheck, AProgramAtItsCapacityLoads) {
  EXPECT_TRUE(errors_of(program_of(kMaxProgramWaypoints)).empty()) << test::dump(errors_of(program_of(kMaxProgramWaypoints)));
}

}  // namespace
}  // namespace motion::config
