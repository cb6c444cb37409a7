#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "drivers/cia402/operating_mode.hpp"
#include "drivers/cia402/scaling.hpp"

namespace motion::drivers::cia402 {
namespace {

TEST(OperatingMode, OnlyTheCyclicSynchronousModesDecode) {
  for (int raw = -128; raw <= 127; ++raw) {
    const auto r = static_cast<std::int8_t>(raw);
    const OperatingMode m = decode_mode(r);
    if (raw == 8 || raw == 9 || raw == 10) {
      EXPECT_EQ(static_cast<int>(m), raw);
      EXPECT_TRUE(is_cyclic_mode(r));
    } else {
      EXPECT_EQ(m, OperatingMode::kNone);
      EXPECT_FALSE(is_cyclic_mode(r));
    }
  }
  EXPECT_STREQ(mode_name(OperatingMode::kCyclicSyncPosition), "csp");
  EXPECT_STREQ(mode_name(OperatingMode::kCyclicSyncVelocity), "csv");
  EXPECT_STREQ(mode_name(OperatingMode::kCyclicSyncTorque), "cst");
}

TEST(ModeSwitch, IsPreparedOutsideAndCompletesWhenTheDriveDisplaysIt) {
  ModeSwitch sw(OperatingMode::kCyclicSyncTorque);
  OperatingMode out = OperatingMode::kNone;
  EXPECT_EQ(sw.step(OperatingMode::kCyclicSyncTorque, out), ModeSwitch::Step::kIdle);
  EXPECT_EQ(out, OperatingMode::kCyclicSyncTorque);

  sw.prepare(OperatingMode::kCyclicSyncPosition);
  EXPECT_TRUE(sw.pending());
  // 6060h goes out at once; the cycle keeps computing for the confirmed mode until 6061h follows.
  EXPECT_EQ(sw.step(OperatingMode::kCyclicSyncTorque, out), ModeSwitch::Step::kPending);
  EXPECT_EQ(out, OperatingMode::kCyclicSyncPosition);
  EXPECT_EQ(sw.active(), OperatingMode::kCyclicSyncTorque);
  EXPECT_EQ(sw.step(OperatingMode::kCyclicSyncPosition, out), ModeSwitch::Step::kDone);
  EXPECT_EQ(sw.active(), OperatingMode::kCyclicSyncPosition);
  EXPECT_EQ(sw.step(OperatingMode::kCyclicSyncPosition, out), ModeSwitch::Step::kIdle);
}

TEST(ModeSwitch, RefusesNonCyclicModes) {
  ModeSwitch sw;
  EXPECT_THROW(sw.prepare(OperatingMode::kNone), std::invalid_argument);
  EXPECT_THROW(sw.prepare(static_cast<OperatingMode>(1)), std::invalid_argument);  // profile position
  EXPECT_FALSE(sw.pending());
}

TEST(AxisScaling, PositionIsOneRevolutionPerCountsPerRevTimesGear) {
  AxisScaling s;
  s.counts_per_rev = 4096.0;
  s.gear_ratio = 50.0;
  EXPECT_DOUBLE_EQ(s.counts_to_rad(4096 * 50), 2.0 * std::numbers::pi);
  EXPECT_EQ(s.rad_to_counts(std::numbers::pi), 4096 * 25);
  EXPECT_EQ(s.rad_to_counts(-std::numbers::pi / 2.0), -4096 * 50 / 4);
  EXPECT_DOUBLE_EQ(s.counts_s_to_rad_s(4096 * 50), 2.0 * std::numbers::pi);  // 1 rev/s
  EXPECT_EQ(s.rad_s_to_counts_s(-2.0 * std::numbers::pi), -4096 * 50);
}

TEST(AxisScaling, RoundTripIsWithinHalfACount) {
  AxisScaling s;
  s.counts_per_rev = 131072.0;
  s.gear_ratio = 3.5;
  const double lsb = 2.0 * std::numbers::pi / (s.counts_per_rev * s.gear_ratio);
  std::mt19937 rng(402);
  std::uniform_real_distribution<double> d(-100.0, 100.0);
  for (int i = 0; i < 1000; ++i) {
    const double q = d(rng);
    EXPECT_LE(std::abs(s.counts_to_rad(s.rad_to_counts(q)) - q), 0.5 * lsb + 1e-12);
    const std::int32_t c = s.rad_to_counts(q);
    EXPECT_EQ(s.rad_to_counts(s.counts_to_rad(c)), c);
  }
}

TEST(AxisScaling, TorqueIsPerMilleOfRatedTorqueThroughTheGear) {
  AxisScaling s;
  s.rated_torque_mnm = 2500;  // 2.5 N m motor
  s.gear_ratio = 10.0;
  EXPECT_DOUBLE_EQ(s.permille_to_nm(1000), 25.0);  // rated torque at the joint
  EXPECT_DOUBLE_EQ(s.permille_to_nm(-500), -12.5);
  EXPECT_EQ(s.nm_to_permille(25.0), 1000);
  EXPECT_EQ(s.nm_to_permille(0.026), 1);  // rounds to the nearest per-mille (0.025 N m each)
  EXPECT_DOUBLE_EQ(s.nm_per_permille(), 0.025);
}

TEST(AxisScaling, OutOfRangeSaturatesInsteadOfWrapping) {
  AxisScaling s;
  s.rated_torque_mnm = 1;
  EXPECT_EQ(s.nm_to_permille(1e9), std::numeric_limits<std::int16_t>::max());
  EXPECT_EQ(s.nm_to_permille(-1e9), std::numeric_limits<std::int16_t>::min());
  EXPECT_EQ(s.rad_to_counts(1e30), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(s.rad_to_counts(-1e30), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(s.rad_to_counts(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(s.nm_to_permille(std::numeric_limits<double>::infinity()),
            std::numeric_limits<std::int16_t>::max());
}

TEST(AxisScaling, ValidateRejectsNonsense) {
  AxisScaling s;
  EXPECT_NO_THROW(s.validate());
  s.counts_per_rev = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = AxisScaling{};
  s.gear_ratio = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = AxisScaling{};
  s.rated_torque_mnm = 0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace motion::drivers::cia402
