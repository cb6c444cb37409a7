// Out-of-range values and unknown choices, each at its value; the bounds themselves load.

#include "config_test_support.hpp"

namespace motion::config {
namespace {

using test::default_text;
using test::errors_of;
using test::expect_single_error;
using test::locate_after;
using test::replace_once;

struct RangeCase {
  const char* from;    ///< "key: default" in motiond.yaml
  const char* anchor;  ///< unique text just before the value
  const char* value;   ///< the bad value
  const char* key;
  const char* reason;
  int occurrence = 0;  ///< of the anchor, when the key repeats across list items
};
void PrintTo(const RangeCase& c, std::ostream* os) { *os << c.key << " = " << c.value; }

class OutOfRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(OutOfRange, IsReportedAtTheValue) {
  const auto& c = GetParam();
  const std::string yaml = replace_once(default_text(), c.from, std::string(c.anchor) + c.value);
  expect_single_error(yaml, locate_after(yaml, c.anchor, c.occurrence), c.key, c.reason);
}

INSTANTIATE_TEST_SUITE_P(
    Loader, OutOfRange,
    ::testing::Values(
        RangeCase{"period_us: 1000", "period_us: ", "49", "rt.period_us",
                  "must be in [50, 100000], got 49"},
        RangeCase{"period_us: 1000", "period_us: ", "100001", "rt.period_us",
                  "must be in [50, 100000]"},
        RangeCase{"shift_us: 200", "shift_us: ", "-1", "rt.shift_us", "must be >= 0, got -1"},
        RangeCase{"priority: 80", "priority: ", "-1", "rt.priority", "must be in [0, 99], got -1"},
        RangeCase{"priority: 80", "priority: ", "100", "rt.priority",
                  "must be in [0, 99], got 100"},
        RangeCase{"cpu: -1", "cpu: ", "-2", "rt.cpu", "must be in [-1, 1023]"},
        RangeCase{"overrun_limit: 10", "overrun_limit: ", "0", "rt.overrun_limit",
                  "must be >= 1, got 0"},
        RangeCase{"stack_prefault_kib: 512", "stack_prefault_kib: ", "-4", "rt.stack_prefault_kib",
                  "must be in [0, "},
        RangeCase{"status_interval_s: 2.0", "status_interval_s: ", "-0.5", "log.status_interval_s",
                  "must be >= 0, got -0.5"},
        RangeCase{"- name: shoulder\n    torque_limit_nm: 200.0",
                  "- name: shoulder\n    torque_limit_nm: ", "0", "axes[0].torque_limit_nm",
                  "must be > 0, got 0"},
        RangeCase{"- name: elbow\n    torque_limit_nm: 200.0\n    velocity_limit_rad_s: 3.0",
                  "- name: elbow\n    torque_limit_nm: 200.0\n    velocity_limit_rad_s: ", "-3",
                  "axes[1].velocity_limit_rad_s", "must be > 0, got -3"},
        RangeCase{"shoulder\n    torque_limit_nm: 200.0\n    velocity_limit_rad_s: 3.0\n    "
                  "acceleration_limit_rad_s2: 10.0",
                  "shoulder\n    torque_limit_nm: 200.0\n    velocity_limit_rad_s: 3.0\n    "
                  "acceleration_limit_rad_s2: ",
                  "0", "axes[0].acceleration_limit_rad_s2", "must be > 0"},
        RangeCase{"stribeck_velocity_rad_s: 0.05, viscous_nm_s: 0.5",
                  "stribeck_velocity_rad_s: ", "0, viscous_nm_s: 0.5",
                  "axes[0].friction.stribeck_velocity_rad_s", "must be > 0"},
        RangeCase{"{coulomb_nm: 0.5,", "{coulomb_nm: ", "-0.5,", "axes[1].friction.coulomb_nm",
                  "must be >= 0", 1},
        RangeCase{"substeps: 10", "substeps: ", "0", "buses[0].substeps",
                  "must be in [1, 1000], got 0"},
        RangeCase{"substeps: 10", "substeps: ", "1001", "buses[0].substeps",
                  "must be in [1, 1000], got 1001"},
        RangeCase{"velocity_filter_hz: 150.0", "velocity_filter_hz: ", "0",
                  "groups[0].velocity_filter_hz", "must be > 0"},
        RangeCase{"{kp: 225.0,", "{kp: ", "-225.0,", "groups[0].pid.gains[1].kp", "must be >= 0",
                  1},
        RangeCase{"move_time_s: 2.0", "move_time_s: ", "0", "program.move_time_s", "must be > 0"},
        RangeCase{"dwell_s: 0.5", "dwell_s: ", "-1", "program.dwell_s", "must be >= 0"},
        // Choices, with the nearest allowed word suggested.
        RangeCase{"level: info", "level: ", "warning", "log.level",
                  "must be one of: trace, debug, info, warn, error, critical, off; got 'warning'; "
                  "did you mean 'warn'?"},
        RangeCase{"clock: real", "clock: ", "rael", "clock",
                  "must be one of: real, sim; got 'rael'; did you mean 'real'?"},
        RangeCase{"anti_windup: back_calculation", "anti_windup: ", "backcalculation",
                  "groups[0].pid.anti_windup", "did you mean 'back_calculation'?"},
        RangeCase{"law: pid", "law: ", "pdi", "groups[0].law", "must be one of: pid, ctc, robust_ctc, adaptive_ctc, impedance, compliant_force; got 'pdi'"},
        RangeCase{"backend: sim", "backend: ", "can", "buses[0].backend",
                  "must be one of: sim, canopen, ethercat; got 'can'"},
        RangeCase{"plant: rigid_2link", "plant: ", "rigid_3link", "buses[0].plant",
                  "did you mean 'rigid_2link'?"}));

struct AcceptCase {
  const char* from;
  const char* to;
  const char* from2 = nullptr;  ///< a second edit, when a bound needs a related value moved
  const char* to2 = nullptr;
};
void PrintTo(const AcceptCase& c, std::ostream* os) {
  *os << test::one_line(c.to);
  if (c.to2 != nullptr) *os << ", " << test::one_line(c.to2);
}

class InRange : public ::testing::TestWithParam<AcceptCase> {};

TEST_P(InRange, Loads) {
  const auto& c = GetParam();
  std::string yaml = replace_once(default_text(), c.from, c.to);
  if (c.from2 != nullptr) yaml = replace_once(yaml, c.from2, c.to2);
  const auto errors = errors_of(yaml);
  EXPECT_TRUE(errors.empty()) << test::dump(errors);
}

INSTANTIATE_TEST_SUITE_P(
    Loader, InRange,
    ::testing::Values(
        AcceptCase{"period_us: 1000", "period_us: 125", "shift_us: 200", "shift_us: 40"},  // 8 kHz
        AcceptCase{"period_us: 1000", "period_us: 50", "shift_us: 200", "shift_us: 10"},
        // 10 Hz puts the velocity filter's Nyquist limit at 5 Hz.
        AcceptCase{"period_us: 1000", "period_us: 100000", "velocity_filter_hz: 150.0",
                   "velocity_filter_hz: 4.5"},
        AcceptCase{"priority: 80", "priority: 0"}, AcceptCase{"priority: 80", "priority: 99"},
        AcceptCase{"overrun_limit: 10", "overrun_limit: 1"},
        AcceptCase{"substeps: 10", "substeps: 1000"}, AcceptCase{"substeps: 10", "substeps: 1"},
        AcceptCase{"period_us: 1000", "period_us: +1000"},
        AcceptCase{"status_interval_s: 2.0", "status_interval_s: 0"},
        AcceptCase{"level: info", "level: off"}, AcceptCase{"clock: real", "clock: sim"},
        AcceptCase{"anti_windup: back_calculation", "anti_windup: none"},
        AcceptCase{"anti_windup: back_calculation", "anti_windup: conditional"},
        AcceptCase{"lock_memory: true", "lock_memory: False"},
        AcceptCase{"dwell_s: 0.5", "dwell_s: !!float 0.5"}));

TEST(OutOfRange, PositionMinMustBeBelowMax) {
  const std::string yaml =
      replace_once(default_text(),
                   "    position_min_rad: -3.2\n    position_max_rad: 3.2\n    "
                   "following_error_limit_rad: 0.2\n    encoder_counts_per_rev: 131072\n    "
                   "initial_position_rad: 0.0\n    friction: {coulomb_nm: 2.0",
                   "    position_min_rad: 3.2\n    position_max_rad: 3.2\n    "
                   "following_error_limit_rad: 0.2\n    encoder_counts_per_rev: 131072\n    "
                   "initial_position_rad: 0.0\n    friction: {coulomb_nm: 2.0");
  expect_single_error(yaml, locate_after(yaml, "position_min_rad: 3.2\n    position_max_rad: "),
                      "axes[0].position_max_rad",
                      "must be greater than position_min_rad (3.2), got 3.2");
}

TEST(OutOfRange, InitialPositionWithinLimits) {
  const std::string yaml =
      replace_once(default_text(), "    initial_position_rad: 0.0\n    friction: {coulomb_nm: 0.5",
                   "    initial_position_rad: 4.0\n    friction: {coulomb_nm: 0.5");
  expect_single_error(yaml, locate_after(yaml, "initial_position_rad: ", 1),
                      "axes[1].initial_position_rad",
                      "must be within [position_min_rad, position_max_rad]");
}

TEST(OutOfRange, IntegerBeyondItsType) {
  const std::string yaml = replace_once(default_text(), "priority: 80", "priority: 99999999999");
  expect_single_error(yaml, locate_after(yaml, "priority: "), "rt.priority", "out of range");
}

}  // namespace
}  // namespace motion::config
