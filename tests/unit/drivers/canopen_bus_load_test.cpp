#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "drivers/canopen/bus_load.hpp"

namespace motion::drivers::canopen {
namespace {

// Hand calculation, standard 11-bit frame: fixed 47 bits (SOF 1, ID 11, RTR 1, IDE 1, r0 1,
// DLC 4, CRC 15, CRC delimiter 1, ACK 2, EOF 7, IFS 3) + 8n data bits, and the 34 + 8n bits from
// SOF to the CRC can carry one stuff bit per 4 after the first.
TEST(BusLoad, FrameLengthsMatchTheHandCalculation) {
  EXPECT_EQ(worst_case_frame_bits(0), 47 + 8);              // SYNC: 33 / 4 = 8 stuff bits
  EXPECT_EQ(worst_case_frame_bits(1), 8 + 47 + 10);         // heartbeat: 41 / 4 = 10
  EXPECT_EQ(worst_case_frame_bits(2), 16 + 47 + 12);        // 49 / 4 = 12
  EXPECT_EQ(worst_case_frame_bits(6), 48 + 47 + 20);        // 81 / 4 = 20
  EXPECT_EQ(worst_case_frame_bits(8), 64 + 47 + 24);        // 97 / 4 = 24 → 135
}

AxisTraffic typical_axis() {
  AxisTraffic a;
  a.rpdo_bytes = {6};     // controlword + target (32 bit)
  a.tpdo_bytes = {6, 8};  // statusword + position; velocity + time stamp
  a.heartbeat_period_ns = 100 * rt::kNanosPerMilli;
  return a;
}

TEST(BusLoad, OneKilohertzAtOneMegabitByHand) {
  BusLoadInput in;
  in.bitrate_bps = 1'000'000;
  in.cycle_ns = rt::kNanosPerMilli;
  in.master_heartbeat_ns = 100 * rt::kNanosPerMilli;
  in.axes = {typical_axis(), typical_axis()};
  const BusLoad l = estimate_bus_load(in);
  // per cycle: SYNC 55 + master heartbeat 65/100, per axis 115 + 115 + 135 + 65/100
  const double per_axis = 115.0 + 115.0 + 135.0 + 0.65;
  const double fixed = 55.0 + 0.65;
  EXPECT_DOUBLE_EQ(l.capacity_bits, 1000.0);
  EXPECT_NEAR(l.per_axis_bits, per_axis, 1e-9);
  EXPECT_NEAR(l.bits_per_cycle, fixed + 2 * per_axis, 1e-9);
  EXPECT_NEAR(l.load, (fixed + 2 * per_axis) / 1000.0, 1e-12);
  // (800 − 55.65) / 365.65 = 2.03 → 2 axes fit under 80 %.
  EXPECT_EQ(l.max_axes, 2);
  EXPECT_NO_THROW(check_bus_load(in));
}

TEST(BusLoad, AboveEightyPercentIsRefusedSayingHowManyAxesFit) {
  BusLoadInput in;
  in.axes = {typical_axis(), typical_axis(), typical_axis()};
  try {
    check_bus_load(in);
    FAIL() << "3 axes at 1 kHz on 1 Mbit/s must not fit";
  } catch (const std::invalid_argument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("2 axes with this mapping fit"), std::string::npos) << w;
    EXPECT_NE(w.find("80%"), std::string::npos) << w;
  }
}

TEST(BusLoad, ScalesWithBitrateAndCycle) {
  BusLoadInput in;
  in.axes = {typical_axis()};
  const double at_1k = estimate_bus_load(in).load;
  in.cycle_ns = 2 * rt::kNanosPerMilli;
  const double at_500 = estimate_bus_load(in).load;
  // PDOs and SYNC halve; heartbeat bits per second stay, so per-cycle they double.
  EXPECT_NEAR(at_500, (55.0 + 365.0 + 2 * 0.65) / 2000.0, 1e-12);
  EXPECT_LT(at_500, at_1k);
  in.cycle_ns = rt::kNanosPerMilli;
  in.bitrate_bps = 500'000;
  EXPECT_NEAR(estimate_bus_load(in).load, 2.0 * at_1k, 1e-12);
  // Max axes at 1 kHz, 1 Mbit/s, with the heaviest single-PDO pair (8 + 8 bytes):
  in.bitrate_bps = 1'000'000;
  in.axes = {AxisTraffic{{8}, {8}, 0}};
  EXPECT_EQ(estimate_bus_load(in).max_axes, (800 - 55) / 270);
}

}  // namespace
}  // namespace motion::drivers::canopen
