// A `backend: ethercat` bus is checked inside the config loader with the bus's own validation,
// so a segment that cannot work is a config error at its key's line and column, before any frame.
#include <gtest/gtest.h>

#include <string>

#include "config/loader.hpp"
#include "daemon/assembly/buses/ethercat_bus_factory.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "tests/unit/daemon/config_check_errors.hpp"
#include "tests/unit/config/config_test_support.hpp"

namespace motion::daemon {
namespace {

using config::test::locate;
using config::test::read_text;
using config::test::replace_once;

std::string example() { return read_text(MOTION_CONFIG_SOURCE_DIR "/examples/ethercat/two_drives.yaml"); }

std::vector<config::ConfigError> errors_of(const std::string& yaml) { return test::config_errors(yaml); }

constexpr const char* kA1 = "ethercat: {position: 1, vendor_id: 0x00000C0D, product_code: 0x00000402, mode: cst}";

TEST(EthercatConfigCheck, TheExampleIsValidAndMapsOntoTheBusParameters) {
  ASSERT_TRUE(errors_of(example()).empty());
  const config::Config c = config::load_string(example(), "t.yaml", config_checks());
  const drivers::ethercat::EthercatBusParams p = ethercat_params(c, c.buses.at(0));
  EXPECT_EQ(p.interface, "ecat0");
  EXPECT_EQ(p.period_ns, 1000 * rt::kNanosPerMicro);
  EXPECT_EQ(p.sync0_shift_ns, 200 * rt::kNanosPerMicro);
  ASSERT_EQ(p.axes.size(), 2u);
  EXPECT_EQ(p.axes[1].position, 1);
  EXPECT_EQ(p.axes[1].vendor_id, 0x0C0Du);
  EXPECT_EQ(p.axes[1].product_code, 0x0402u);
  EXPECT_EQ(p.axes[0].mode, drivers::OperatingMode::kCyclicSyncPosition);
  EXPECT_EQ(p.axes[1].mode, drivers::OperatingMode::kCyclicSyncTorque);
  EXPECT_EQ(p.axes[1].origin, "axes[1].ethercat");
}

TEST(EthercatConfigCheck, AGapInThePositionsIsAnErrorAtTheBusAxes) {
  const std::string yaml = replace_once(example(), kA1, "ethercat: {position: 3, mode: cst}");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "buses[0].axes");
  EXPECT_EQ(errors[0].line, locate(yaml, "axes: [a0, a1]").line);
  EXPECT_NE(errors[0].reason.find("positions 0..1"), std::string::npos) << errors[0].reason;
}

TEST(EthercatConfigCheck, AMappingWithoutTheModesTargetIsAnErrorAtTheAxis) {
  // CST without 6071h (target torque): only the controlword and the mode.
  const std::string yaml =
      replace_once(example(), kA1, "ethercat: {position: 1, mode: cst, rx_objects: [[0x6040, 0], [0x6060, 0]]}");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "axes[1].ethercat");
  EXPECT_EQ(errors[0].line, locate(yaml, "ethercat: {position: 1, mode: cst, rx").line);
}

TEST(EthercatConfigCheck, TheSimulatedClockIsRefusedAtTheBackend) {
  const std::string yaml = replace_once(example(), "clock: real", "clock: sim");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "buses[0].backend");
  EXPECT_EQ(errors[0].line, locate(yaml, "backend: ethercat").line);
}

TEST(EthercatConfigCheck, TheInterfaceIsRequired) {
  const std::string yaml = replace_once(example(), "    interface: ecat0\n", "");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].key, "buses[0].interface");
}

TEST(EthercatConfigCheck, AnAxisOfTheBusWithoutAPositionIsAnError) {
  const std::string yaml = replace_once(example(), std::string("    ") + kA1 + "\n", "");
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_NE(errors[0].reason.find("has no ethercat.position"), std::string::npos) << errors[0].reason;
}

}  // namespace
}  // namespace motion::daemon
