// The daemon's CANopen checks run inside the config loader, so a mapping that cannot work is a
// config error at its key's line and column, before any bus traffic.
#include <gtest/gtest.h>

#include <string>

#include "config/loader.hpp"
#include "daemon/assembly/buses/canopen_bus_factory.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "tests/unit/daemon/config_check_errors.hpp"
#include "drivers/canopen/bus_load.hpp"
#include "drivers/canopen/canopen_bus.hpp"
#include "tests/unit/config/config_test_support.hpp"

namespace motion::daemon {
namespace {

using config::test::concat;
using config::test::locate;
using config::test::read_text;
using config::test::replace_once;

std::string example() { return read_text(MOTION_CONFIG_SOURCE_DIR "/examples/can/three_drives.yaml"); }

std::vector<config::ConfigError> errors_of(const std::string& yaml) { return test::config_errors(yaml); }

constexpr const char* kZ = "can: {node_id: 3, mode: csp, rated_torque_mnm: 1000, heartbeat_producer_ms: 20, heartbeat_consumer_ms: 100";

TEST(CanOpenConfigCheck, TheExampleIsValid) { EXPECT_TRUE(errors_of(example()).empty()); }

TEST(CanOpenConfigCheck, AMappingWithoutTheModesTargetIsAnErrorAtTheAxisCanSection) {
  const std::string yaml = replace_once(example(), kZ, concat(kZ, ", rpdos: [[[24640, 0]]]"));
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "axes[2].can");
  EXPECT_EQ(errors[0].line, locate(yaml, kZ).line);
  EXPECT_NE(errors[0].reason.find("607A"), std::string::npos) << errors[0].reason;
  EXPECT_NE(errors[0].reason.find("csp"), std::string::npos) << errors[0].reason;
}

TEST(CanOpenConfigCheck, APdoOverEightBytesIsAnErrorAtThatPdo) {
  // controlword (2) + target position (4) + target velocity (4) = 10 bytes
  const std::string yaml =
      replace_once(example(), kZ, concat(kZ, ", rpdos: [[[24640, 0], [24698, 0], [24831, 0]]]"));
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "axes[2].can.rpdos[0]");
  EXPECT_EQ(errors[0].line, locate(yaml, kZ).line);
  EXPECT_NE(errors[0].reason.find("a CAN frame holds 64"), std::string::npos) << errors[0].reason;
}

TEST(CanOpenConfigCheck, ABusOverEightyPercentSaysHowManyAxesFit) {
  // Three axes at 500 Hz fit 1 Mbit/s with the default mapping; at 250 kbit/s they do not.
  const std::string yaml = replace_once(example(), "bitrate_bps: 1000000", "bitrate_bps: 250000");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "buses[0].axes");
  EXPECT_EQ(errors[0].line, locate(yaml, "axes: [x, y, z]").line);
  // The count in the message is the estimator's, for this very mapping.
  const config::Config ok = config::load_string(example(), "ok.yaml");
  config::Config slow = ok;
  slow.buses[0].bitrate_bps = 250000;
  const auto load = drivers::canopen::estimate_bus_load(drivers::canopen::CanOpenBus::load_input(canopen_params(slow, slow.buses[0])));
  ASSERT_LT(load.max_axes, 3);
  EXPECT_NE(errors[0].reason.find(std::to_string(load.max_axes) + " axes with this mapping fit"), std::string::npos)
      << errors[0].reason;
}

TEST(CanOpenConfigCheck, OtherChecksComeFirst) {
  // A config that fails the loader's own checks is not handed to the CAN check.
  const std::string yaml = replace_once(replace_once(example(), "bitrate_bps: 1000000", "bitrate_bps: 250000"),
                                        "shift_us: 300", "shift_us: -300");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "rt.shift_us");
}

}  // namespace
}  // namespace motion::daemon
