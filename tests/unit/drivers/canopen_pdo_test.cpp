#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>

#include "drivers/canopen/pdo_mapping.hpp"

namespace motion::drivers::canopen {
namespace {

using Objects = std::vector<std::pair<std::uint16_t, std::uint8_t>>;

TEST(PdoIntegers, EveryWidthRoundTripsItsExtremesWithSignExtension) {
  for (const int bytes : {1, 2, 4}) {
    const std::int64_t smax = (std::int64_t{1} << (8 * bytes - 1)) - 1;
    const std::int64_t smin = -smax - 1;
    const std::int64_t umax = (std::int64_t{1} << (8 * bytes)) - 1;
    std::uint8_t buf[8] = {};
    for (const std::int64_t v : {smin, smin + 1, std::int64_t{-1}, std::int64_t{0}, std::int64_t{1}, smax}) {
      put_integer(buf, v, bytes);
      EXPECT_EQ(get_integer(buf, bytes, true), v) << bytes;
    }
    for (const std::int64_t v : {std::int64_t{0}, smax, smax + 1, umax}) {
      put_integer(buf, v, bytes);
      EXPECT_EQ(get_integer(buf, bytes, false), v) << bytes;
    }
  }
}

TEST(PdoMap, LayoutIsLittleEndianInMappingOrder) {
  const PdoMap m = PdoMap::compile({{0x6040, 0}, {0x607A, 0}, {0x6060, 0}}, true, "rpdo1");
  EXPECT_EQ(m.length(), 7);
  RawOutputs o;
  o.controlword = 0x010F;
  o.target_position = -2;  // 0xFFFFFFFE
  o.mode = 8;
  CanFrame f;
  m.pack(o, f);
  EXPECT_EQ(f.len, 7);
  const std::array<std::uint8_t, 8> expected = {0x0F, 0x01, 0xFE, 0xFF, 0xFF, 0xFF, 0x08, 0x00};
  EXPECT_EQ(f.data, expected);
  EXPECT_EQ(m.mapping_entries(), (std::vector<std::uint32_t>{0x60400010, 0x607A0020, 0x60600008}));
}

TEST(PdoMap, EveryMappableTypePacksAndUnpacksBothDirections) {
  std::mt19937 rng(301);
  const PdoMap rx_a = PdoMap::compile({{0x6040, 0}, {0x6060, 0}, {0x607A, 0}}, true, "a");
  const PdoMap rx_b = PdoMap::compile({{0x60FF, 0}, {0x6071, 0}}, true, "b");
  const PdoMap tx_a = PdoMap::compile({{0x6041, 0}, {0x6061, 0}, {0x6064, 0}}, false, "c");
  const PdoMap tx_b = PdoMap::compile({{0x606C, 0}, {0x6077, 0}, {0x603F, 0}}, false, "d");
  const PdoMap tx_c = PdoMap::compile({{0x1013, 0}, {0x6041, 0}}, false, "e");
  for (int i = 0; i < 2000; ++i) {
    RawOutputs o;
    o.controlword = static_cast<std::uint16_t>(rng());
    o.mode = static_cast<std::int8_t>(rng());
    o.target_position = static_cast<std::int32_t>(rng());
    o.target_velocity = static_cast<std::int32_t>(rng());
    o.target_torque = static_cast<std::int16_t>(rng());
    RawOutputs back;
    CanFrame f;
    rx_a.pack(o, f);
    ASSERT_TRUE(rx_a.unpack(f, back));
    rx_b.pack(o, f);
    ASSERT_TRUE(rx_b.unpack(f, back));
    EXPECT_EQ(back.controlword, o.controlword);
    EXPECT_EQ(back.mode, o.mode);
    EXPECT_EQ(back.target_position, o.target_position);
    EXPECT_EQ(back.target_velocity, o.target_velocity);
    EXPECT_EQ(back.target_torque, o.target_torque);

    RawInputs in;
    in.statusword = static_cast<std::uint16_t>(rng());
    in.mode_display = static_cast<std::int8_t>(rng());
    in.position = static_cast<std::int32_t>(rng());
    in.velocity = static_cast<std::int32_t>(rng());
    in.torque = static_cast<std::int16_t>(rng());
    in.error_code = static_cast<std::uint16_t>(rng());
    in.timestamp_us = static_cast<std::uint32_t>(rng());
    RawInputs got;
    for (const PdoMap* m : {&tx_a, &tx_b, &tx_c}) {
      m->pack(in, f);
      ASSERT_TRUE(m->unpack(f, got));
    }
    EXPECT_EQ(got.statusword, in.statusword);
    EXPECT_EQ(got.mode_display, in.mode_display);
    EXPECT_EQ(got.position, in.position);
    EXPECT_EQ(got.velocity, in.velocity);
    EXPECT_EQ(got.torque, in.torque);
    EXPECT_EQ(got.error_code, in.error_code);
    EXPECT_EQ(got.timestamp_us, in.timestamp_us);
  }
}

TEST(PdoMap, ShortLongErrorAndRemoteFramesAreRefusedAndLeaveTheValuesAlone) {
  const PdoMap m = PdoMap::compile({{0x6041, 0}, {0x6064, 0}}, false, "tpdo1");
  RawInputs v;
  v.statusword = 0x1234;
  CanFrame f;
  f.data = {0x27, 0x02, 1, 2, 3, 4, 5, 6};
  for (const int len_int : {0, 5, 7, 8}) {
    const auto len = static_cast<std::uint8_t>(len_int);
    f.len = len;
    EXPECT_FALSE(m.unpack(f, v)) << int(len);
    EXPECT_EQ(v.statusword, 0x1234);
  }
  f.len = 6;
  f.flags = CanFrame::kError;
  EXPECT_FALSE(m.unpack(f, v));
  // A remote request on the TPDO's COB-ID (another master asking for it) has the right DLC
  // but no data: it is not the drive's feedback.
  f.flags = CanFrame::kRtr;
  EXPECT_FALSE(m.unpack(f, v));
  EXPECT_EQ(v.statusword, 0x1234);
  f.flags = 0;
  EXPECT_TRUE(m.unpack(f, v));
  EXPECT_EQ(v.statusword, 0x0227);
}

TEST(PdoMap, CompileRefusesWhatDoesNotFitOrDoesNotBelong) {
  // 16 + 32 + 32 bits = 10 bytes
  EXPECT_THROW(PdoMap::compile({{0x6040, 0}, {0x607A, 0}, {0x60FF, 0}}, true, "x"), std::invalid_argument);
  try {
    PdoMap::compile({{0x6041, 0}, {0x6064, 0}, {0x606C, 0}}, false, "motiond.yaml:12:5");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("motiond.yaml:12:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("8 bytes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PdoMap::compile({{0x6041, 0}}, true, "x"), std::invalid_argument);   // TPDO object in RPDO
  EXPECT_THROW(PdoMap::compile({{0x6040, 0}}, false, "x"), std::invalid_argument);  // and back
  EXPECT_THROW(PdoMap::compile({{0x6040, 0}, {0x6040, 0}}, true, "x"), std::invalid_argument);
  EXPECT_THROW(PdoMap::compile({{0x2000, 0}}, true, "x"), std::invalid_argument);
  EXPECT_THROW(PdoMap::compile({{0x6040, 1}}, true, "x"), std::invalid_argument);
  EXPECT_THROW(PdoMap::compile({}, true, "x"), std::invalid_argument);
  // Exactly 8 bytes fits.
  EXPECT_EQ(PdoMap::compile({{0x6041, 0}, {0x6077, 0}, {0x6064, 0}}, false, "x").length(), 8);
}

TEST(PdoMap, ModeCheckNamesWhatIsMissing) {
  const auto rx = [](Objects o) { return PdoMap::compile(o, true, "r"); };
  const auto tx = [](Objects o) { return PdoMap::compile(o, false, "t"); };
  const std::vector<PdoMap> feedback = {tx({{0x6041, 0}, {0x6064, 0}}), tx({{0x606C, 0}})};
  EXPECT_NO_THROW(check_mapping_for_mode({rx({{0x6040, 0}, {0x607A, 0}})}, feedback,
                                         OperatingMode::kCyclicSyncPosition, "a"));
  EXPECT_NO_THROW(check_mapping_for_mode({rx({{0x6040, 0}, {0x60FF, 0}})}, feedback,
                                         OperatingMode::kCyclicSyncVelocity, "a"));
  EXPECT_NO_THROW(check_mapping_for_mode({rx({{0x6040, 0}, {0x6071, 0}})}, feedback,
                                         OperatingMode::kCyclicSyncTorque, "a"));
  // CST without a torque target.
  try {
    check_mapping_for_mode({rx({{0x6040, 0}, {0x607A, 0}})}, feedback, OperatingMode::kCyclicSyncTorque,
                           "motiond.yaml:40:9");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("6071h"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("motiond.yaml:40:9"), std::string::npos);
  }
  // CSV without velocity feedback, CSP without a statusword.
  EXPECT_THROW(check_mapping_for_mode({rx({{0x6040, 0}, {0x60FF, 0}})}, {tx({{0x6041, 0}, {0x6064, 0}})},
                                      OperatingMode::kCyclicSyncVelocity, "a"),
               std::invalid_argument);
  EXPECT_THROW(check_mapping_for_mode({rx({{0x6040, 0}, {0x607A, 0}})}, {tx({{0x6064, 0}})},
                                      OperatingMode::kCyclicSyncPosition, "a"),
               std::invalid_argument);
  EXPECT_THROW(check_mapping_for_mode({rx({{0x607A, 0}})}, feedback, OperatingMode::kCyclicSyncPosition, "a"),
               std::invalid_argument);
  EXPECT_THROW(check_mapping_for_mode({rx({{0x6040, 0}, {0x607A, 0}})}, feedback, OperatingMode::kNone, "a"),
               std::invalid_argument);
}

}  // namespace
}  // namespace motion::drivers::canopen
