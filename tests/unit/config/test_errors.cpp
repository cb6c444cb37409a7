// Each class of key-level error, pinned to its line and column. Every case edits the embedded
// default in one place; the expected place is computed from the edited text, not from yaml-cpp.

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

void expect_error(const std::vector<ConfigError>& errors, const std::string& key, Place where,
                  const std::string& reason_part) {
  const ConfigError* e = test::find_error(errors, key);
  ASSERT_NE(e, nullptr) << "no error for " << key << " in\n" << test::dump(errors);
  EXPECT_EQ(e->line, where.line) << e->to_string();
  EXPECT_EQ(e->column, where.column) << e->to_string();
  EXPECT_NE(e->reason.find(reason_part), std::string::npos) << e->to_string();
}

// --- syntax ---------------------------------------------------------------------------------

struct SyntaxCase {
  const char* from;
  const char* to;
  const char* culprit;  ///< the character the parser stops at
};
void PrintTo(const SyntaxCase& c, std::ostream* os) { *os << test::one_line(c.to); }

class SyntaxError : public ::testing::TestWithParam<SyntaxCase> {};

TEST_P(SyntaxError, IsReportedAtTheOffendingCharacter) {
  const auto& c = GetParam();
  const std::string yaml = replace_once(default_text(), c.from, c.to);
  expect_single_error(yaml, locate(yaml, c.culprit), "", "YAML syntax error");
}

INSTANTIATE_TEST_SUITE_P(
    Loader, SyntaxError,
    ::testing::Values(SyntaxCase{"priority: 80 ", "priority: @80 ", "@80"},  // reserved indicator
                      SyntaxCase{"  status_interval_s", "\tstatus_interval_s", "\tstatus"},  // tab
                      SyntaxCase{"level: info", "level: info: loud", ": loud"},   // a: b: c
                      SyntaxCase{"group: arm", "group: *nowhere", "*nowhere"}));  // bad alias

// --- unknown keys ---------------------------------------------------------------------------

TEST(UnknownKey, IsReportedAtTheKeyWithTheNearestKnownKey) {
  const std::string yaml = replace_once(default_text(), "  period_us: 1000", "  peroid_us: 1000");
  expect_single_error(yaml, locate(yaml, "peroid_us"), "rt.peroid_us",
                      "unknown key; did you mean 'period_us'?");
}

TEST(UnknownKey, InsideAListItem) {
  const std::string yaml = replace_once(default_text(), "    substeps: 10", "    sub_steps: 10");
  expect_single_error(yaml, locate(yaml, "sub_steps"), "buses[0].sub_steps",
                      "did you mean 'substeps'?");
}

TEST(UnknownKey, InsideAFlowMap) {
  const std::string yaml = replace_once(default_text(), "{kp: 225.0,", "{kq: 225.0, kp: 225.0,");
  expect_single_error(yaml, locate(yaml, "kq"), "groups[0].pid.gains[1].kq", "unknown key");
}

TEST(UnknownKey, AtTopLevel) {
  const std::string yaml = replace_once(default_text(), "\nlog:\n", "\nlogging:\n");
  expect_single_error(yaml, locate(yaml, "logging"), "logging", "did you mean 'log'?");
}

TEST(UnknownKey, WithoutANearKeyHasNoSuggestion) {
  const std::string yaml = default_text() + "zzzz: 1\n";
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1U) << test::dump(errors);
  EXPECT_EQ(errors[0].reason, "unknown key");
  EXPECT_EQ(errors[0].line, locate(yaml, "zzzz").line);
}

// --- duplicate keys -------------------------------------------------------------------------

TEST(DuplicateKey, IsReportedAtTheSecondWithThePlaceOfTheFirst) {
  const std::string yaml = replace_once(default_text(), "  cpu: -1", "  priority: 90\n  cpu: -1");
  const Place first = locate(yaml, "priority: 80");
  expect_single_error(yaml, locate(yaml, "priority: 90"), "rt.priority",
                      "duplicate key; first defined at line " + std::to_string(first.line) +
                          ", column " + std::to_string(first.column));
}

TEST(DuplicateKey, InAFlowMap) {
  const std::string yaml =
      replace_once(default_text(), "{coulomb_nm: 0.5,", "{coulomb_nm: 0.5, coulomb_nm: 0.7,");
  const Place first = locate(yaml, "coulomb_nm: 0.5");
  expect_single_error(yaml, locate(yaml, "coulomb_nm: 0.7"), "axes[1].friction.coulomb_nm",
                      "first defined at line " + std::to_string(first.line) + ", column " +
                          std::to_string(first.column));
}

TEST(DuplicateKey, OfAWholeSection) {
  const std::string yaml = default_text() + "log:\n  level: warn\n";
  expect_single_error(yaml, locate(yaml, "log:", 1), "log", "duplicate key");
}

// --- missing keys ---------------------------------------------------------------------------

TEST(MissingKey, IsReportedAtTheMapThatLacksIt) {
  const std::string yaml = replace_once(
      default_text(),
      "    position_max_rad: 3.2\n    following_error_limit_rad: 0.2\n    encoder_counts_per_rev: "
      "131072\n    initial_position_rad: 0.0\n    friction: {coulomb_nm: 2.0",
      "    following_error_limit_rad: 0.2\n    encoder_counts_per_rev: 131072\n    "
      "initial_position_rad: 0.0\n    friction: {coulomb_nm: 2.0");
  // The item's map begins at its first key, after "- ".
  expect_single_error(yaml, locate_after(yaml, "  - ", 0), "axes[0].position_max_rad",
                      "missing required key 'position_max_rad'");
}

TEST(MissingKey, AxisName) {
  const std::string yaml =
      replace_once(default_text(), "  - name: elbow\n    torque_limit_nm", "  - torque_limit_nm");
  const auto errors = errors_of(yaml);
  expect_error(errors, "axes[1].name", locate(yaml, "torque_limit_nm", 1),
               "missing required key 'name'");
}

TEST(MissingKey, TopLevelSection) {
  const std::string text = default_text();
  const std::string yaml =
      text.substr(0, text.find("\ngroups:\n") + 1) + text.substr(text.find("\nprogram:\n") + 1);
  const auto errors = errors_of(yaml);
  // The document's map begins at its first key.
  expect_error(errors, "groups", locate(yaml, "clock:"), "missing required key 'groups'");
}

TEST(MissingKey, ProgramGroupOnlyWhenEnabled) {
  const std::string without = replace_once(default_text(), "  group: arm\n", "");
  expect_single_error(without, locate(without, "enabled: true"), "program.group",
                      "missing required key 'group'");
  const std::string disabled = replace_once(without, "  enabled: true", "  enabled: false");
  EXPECT_TRUE(errors_of(disabled).empty()) << test::dump(errors_of(disabled));
}

TEST(MissingKey, AnEmptyListIsNotEnough) {
  const std::string yaml = replace_once(default_text(),
                                        "      gains:\n        - {kp: 7987.5, ki: 79875.0, kd: "
                                        "266.25}\n        - {kp: 225.0, ki: 2250.0, kd: 7.5}",
                                        "      gains: []");
  expect_single_error(yaml, locate(yaml, "[]"), "groups[0].pid.gains", "at least 1 item");
}

// --- wrong types ----------------------------------------------------------------------------

struct TypeCase {
  const char* from;
  const char* to;
  const char* anchor;  ///< unique text just before the value the error points at
  const char* key;
  const char* reason;
};
void PrintTo(const TypeCase& c, std::ostream* os) { *os << c.key << " = " << test::one_line(c.to); }

class WrongType : public ::testing::TestWithParam<TypeCase> {};

TEST_P(WrongType, IsReportedAtTheValue) {
  const auto& c = GetParam();
  const std::string yaml = replace_once(default_text(), c.from, c.to);
  expect_single_error(yaml, locate_after(yaml, c.anchor), c.key, c.reason);
}

INSTANTIATE_TEST_SUITE_P(
    Loader, WrongType,
    ::testing::Values(
        TypeCase{"- name: shoulder\n    torque_limit_nm: 200.0",
                 "- name: shoulder\n    torque_limit_nm: abc", "shoulder\n    torque_limit_nm: ",
                 "axes[0].torque_limit_nm", "expected a number, got a string 'abc'"},
        TypeCase{"period_us: 1000", "period_us: abc", "period_us: ", "rt.period_us",
                 "expected an integer, got a string 'abc'"},
        TypeCase{"period_us: 1000", "period_us: \"1000\"", "period_us: ", "rt.period_us",
                 "expected an integer, got a string '1000'"},
        TypeCase{"period_us: 1000", "period_us: 1000.5", "period_us: ", "rt.period_us",
                 "expected an integer, got a number '1000.5'"},
        TypeCase{"lock_memory: true", "lock_memory: yes", "lock_memory: ", "rt.lock_memory",
                 "expected a boolean (true or false), got a string 'yes'"},
        TypeCase{"lock_memory: true", "lock_memory: 1", "lock_memory: ", "rt.lock_memory",
                 "expected a boolean (true or false), got a number '1'"},
        TypeCase{"log:\n  level: info\n  status_interval_s: 2.0", "log: [info, 2.0]",
                 "log: ", "log", "expected a map, got a sequence"},
        TypeCase{"    axes: [shoulder, elbow]\n\ngroups", "    axes: shoulder\n\ngroups",
                 "rigid_2link\n    substeps: 10       # RK4 steps per cycle (10 kHz integration at "
                 "1 kHz)\n    axes: ",
                 "buses[0].axes", "expected a sequence, got a string 'shoulder'"},
        TypeCase{"  level: info", "  level: [info]", "  level: ", "log.level",
                 "expected a string, got a sequence"},
        TypeCase{"- [1.0, -1.2]", "- [1.0, {x: 1}]", "- [1.0, ", "program.waypoints[1][1]",
                 "expected a number, got a map"}));

TEST(WrongType, ASignIsNotANumber) {
  for (const std::string bad : {"+-1.0", "+", "1.0.0", "0x10", "1,5"}) {
    const std::string yaml = replace_once(default_text(), "dwell_s: 0.5", "dwell_s: " + bad);
    expect_single_error(yaml, locate_after(yaml, "dwell_s: "), "program.dwell_s",
                        "expected a number, got a string '" + bad + "'");
  }
}

TEST(WrongType, ANullValueIsReportedAtItsKey) {
  // yaml-cpp marks a null at the next token, which may be lines away; the key is the place.
  const std::string yaml = replace_once(default_text(), "  dwell_s: 0.5", "  dwell_s:");
  expect_single_error(yaml, locate(yaml, "dwell_s:"), "program.dwell_s",
                      "expected a number, got null");
}

// --- NaN and infinity -----------------------------------------------------------------------

class NonFinite : public ::testing::TestWithParam<const char*> {};

TEST_P(NonFinite, IsRejectedForAnyFloat) {
  const std::string bad = GetParam();
  {
    const std::string yaml =
        replace_once(default_text(), "status_interval_s: 2.0", "status_interval_s: " + bad);
    expect_single_error(yaml, locate_after(yaml, "status_interval_s: "), "log.status_interval_s",
                        "expected a finite number, got '" + bad + "'");
  }
  {
    const std::string yaml = replace_once(default_text(), "kd: 7.5}", "kd: " + bad + "}");
    expect_single_error(yaml, locate_after(yaml, "{kp: 225.0, ki: 2250.0, kd: "),
                        "groups[0].pid.gains[1].kd", "NaN and infinity are not allowed");
  }
  {
    const std::string yaml = replace_once(default_text(), "[1.0, -1.2]", "[1.0, " + bad + "]");
    expect_single_error(yaml, locate_after(yaml, "[1.0, "), "program.waypoints[1][1]",
                        "NaN and infinity are not allowed");
  }
}

INSTANTIATE_TEST_SUITE_P(Loader, NonFinite,
                         ::testing::Values(".nan", ".NaN", ".NAN", ".inf", ".Inf", "-.inf", "+.inf",
                                           "-.INF", "nan", "inf"));

TEST(NonFinite, AnOverflowingNumberIsOutOfRange) {
  const std::string yaml = replace_once(default_text(), "dwell_s: 0.5", "dwell_s: 1e999");
  expect_single_error(yaml, locate(yaml, "1e999"), "program.dwell_s", "out of range");
}

}  // namespace
}  // namespace motion::config
