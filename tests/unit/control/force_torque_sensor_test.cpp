// The simulated force/torque sensor against the closed forms of its parts: a first-order
// filter, a bias and its tare, clipping, the variance of filtered white noise, seeding; and the
// wrench transforms between a sensor frame and the tool point.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "control/environment/force_torque_sensor.hpp"
#include "control/environment/wrench.hpp"

namespace motion::control {
namespace {

constexpr double kT = 1e-3;

Wrench wrench(const Vec3& f, const Vec3& t) { return Wrench{f, t}; }

TEST(ForceTorqueSensor, StepThroughItsFilterIsFirstOrderAtTheCutoff) {
  ForceTorqueSensorParams p;
  p.cutoff_hz = 100.0;
  ForceTorqueSensor s(p, kT);
  s.reset(Wrench{});
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * 100.0 * kT);
  const Wrench step = wrench(Vec3(10.0, -4.0, 2.0), Vec3(0.5, 0.0, -1.0));
  for (int k = 1; k <= 30; ++k) {
    const ForceTorqueReading& r = s.sample(step);
    const double fraction = 1.0 - std::pow(1.0 - alpha, k);
    EXPECT_LT((r.wrench.force_n - fraction * step.force_n).norm(), 1e-12);
    EXPECT_LT((r.wrench.torque_nm - fraction * step.torque_nm).norm(), 1e-12);
    EXPECT_FALSE(r.saturated);
  }
}

TEST(ForceTorqueSensor, BiasShowsUntilTared) {
  ForceTorqueSensorParams p;
  p.force_bias_n = Vec3(1.5, -0.5, 3.0);
  p.torque_bias_nm = Vec3(0.0, 0.1, 0.0);
  ForceTorqueSensor s(p, kT);
  const Wrench none{};
  s.reset(none);
  for (int k = 0; k < 100; ++k) s.sample(none);
  EXPECT_LT((s.reading().wrench.force_n - p.force_bias_n).norm(), 1e-12);
  s.tare();
  const Wrench load = wrench(Vec3(0.0, 0.0, 20.0), Vec3::Zero());
  for (int k = 0; k < 200; ++k) s.sample(load);
  EXPECT_LT((s.reading().wrench.force_n - load.force_n).norm(), 1e-9);
  EXPECT_LT(s.reading().wrench.torque_nm.norm(), 1e-9);
}

TEST(ForceTorqueSensor, AnAveragedTareLeavesAFractionOfTheNoiseInTheZero) {
  ForceTorqueSensorParams p;
  p.force_bias_n = Vec3(2.0, -1.0, 3.0);
  p.force_noise_n = Vec3::Constant(1.0);
  p.cutoff_hz = 50.0;
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * 50.0 * kT);
  const double sigma = std::sqrt(alpha / (2.0 - alpha));  // of one filtered sample
  // Over many seeds: a one-sample tare keeps σ of error in its zero, a 400-sample one far less.
  double single = 0.0, averaged = 0.0;
  const int seeds = 200;
  for (int seed = 1; seed <= seeds; ++seed) {
    for (std::uint32_t n : {1U, 400U}) {
      p.seed = static_cast<std::uint64_t>(seed);
      ForceTorqueSensor s(p, kT);
      s.reset(Wrench{});
      for (int k = 0; k < 50; ++k) s.sample(Wrench{});
      s.tare(n);
      for (std::uint32_t k = 0; k < n; ++k) s.sample(Wrench{});
      EXPECT_FALSE(s.taring());
      // The zero's error: the mean of many later readings (their noise averages out).
      Vec3 mean = Vec3::Zero();
      for (int k = 0; k < 2000; ++k) mean += s.sample(Wrench{}).wrench.force_n / 2000.0;
      (n == 1 ? single : averaged) += mean.squaredNorm() / (3.0 * seeds);
    }
  }
  EXPECT_NEAR(std::sqrt(single), sigma, 0.25 * sigma);
  EXPECT_LT(std::sqrt(averaged), 0.25 * sigma);
}

TEST(ForceTorqueSensor, GaugesClipAtTheirRangeAndSaySo) {
  ForceTorqueSensorParams p;
  p.force_range_n = 100.0;
  p.torque_range_nm = 5.0;
  ForceTorqueSensor s(p, kT);
  s.reset(Wrench{});
  for (int k = 0; k < 200; ++k) s.sample(wrench(Vec3(0.0, -250.0, 40.0), Vec3(0.0, 0.0, 2.0)));
  EXPECT_TRUE(s.reading().saturated);
  EXPECT_NEAR(s.reading().wrench.force_n.y(), -100.0, 1e-9);
  EXPECT_NEAR(s.reading().wrench.force_n.z(), 40.0, 1e-9);
  s.sample(wrench(Vec3(0.0, 0.0, 40.0), Vec3(0.0, 0.0, 9.0)));
  EXPECT_TRUE(s.reading().saturated);  // the torque gauge now
  s.sample(wrench(Vec3(0.0, 0.0, 40.0), Vec3::Zero()));
  EXPECT_FALSE(s.reading().saturated);
}

TEST(ForceTorqueSensor, FilteredNoiseHasTheVarianceOfAFirstOrderFilter) {
  ForceTorqueSensorParams p;
  p.force_noise_n = Vec3(0.5, 1.0, 2.0);
  p.cutoff_hz = 50.0;
  p.seed = 99;
  ForceTorqueSensor s(p, kT);
  s.reset(Wrench{});
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * 50.0 * kT);
  for (int k = 0; k < 200; ++k) s.sample(Wrench{});  // forget the start
  const int n = 100000;
  Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const Vec3 f = s.sample(Wrench{}).wrench.force_n;
    sum += f;
    sum2 += f.cwiseProduct(f);
  }
  for (int i = 0; i < 3; ++i) {
    const double mean = sum[i] / n;
    const double var = sum2[i] / n - mean * mean;
    const double expected = p.force_noise_n[i] * p.force_noise_n[i] * alpha / (2.0 - alpha);
    EXPECT_NEAR(var, expected, 0.05 * expected) << i;
    EXPECT_NEAR(mean, 0.0, 0.05 * p.force_noise_n[i]);
  }
}

TEST(ForceTorqueSensor, TheSeedFixesTheSequence) {
  ForceTorqueSensorParams p;
  p.force_noise_n = Vec3::Constant(1.0);
  p.torque_noise_nm = Vec3::Constant(0.1);
  ForceTorqueSensor a(p, kT), b(p, kT);
  p.seed = 2;
  ForceTorqueSensor c(p, kT);
  for (ForceTorqueSensor* s : {&a, &b, &c}) s->reset(Wrench{});
  bool differs = false;
  for (int k = 0; k < 50; ++k) {
    const Vec3 fa = a.sample(Wrench{}).wrench.force_n;
    EXPECT_EQ(fa, b.sample(Wrench{}).wrench.force_n);
    differs = differs || fa != c.sample(Wrench{}).wrench.force_n;
  }
  EXPECT_TRUE(differs);
}

TEST(ForceTorqueSensor, RefusesBadParameters) {
  const auto refused = [](auto edit, double period = kT) {
    ForceTorqueSensorParams p;
    edit(p);
    EXPECT_THROW(ForceTorqueSensor(p, period), std::invalid_argument);
  };
  refused([](ForceTorqueSensorParams& p) { p.force_noise_n.x() = -1.0; });
  refused([](ForceTorqueSensorParams& p) { p.torque_bias_nm.z() = std::numeric_limits<double>::quiet_NaN(); });
  refused([](ForceTorqueSensorParams& p) { p.force_range_n = 0.0; });
  refused([](ForceTorqueSensorParams& p) { p.cutoff_hz = 500.0; });  // Nyquist at 1 kHz
  refused([](ForceTorqueSensorParams&) {}, 0.0);
}

TEST(Wrench, AForceAtALeverArmGivesItsTorqueInTheSensorFrame) {
  // Sensor at (0, 0, 1), turned 90° about z; a 10 N force along base −z at (0.2, 0, 1).
  Eigen::Isometry3d sensor = Eigen::Isometry3d::Identity();
  sensor.translation() = Vec3(0.0, 0.0, 1.0);
  sensor.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 f(0.0, 0.0, -10.0), point(0.2, 0.0, 1.0);
  const Wrench w = wrench_in_frame(f, point, sensor);
  EXPECT_LT((w.force_n - Vec3(0.0, 0.0, -10.0)).norm(), 1e-12);
  // Base torque (0.2, 0, 0) × (0, 0, −10) = (0, 2, 0); in sensor axes (base y is sensor −x).
  EXPECT_LT((w.torque_nm - Vec3(2.0, 0.0, 0.0)).norm(), 1e-12);
  // Back at the point of application: the force alone, no torque.
  const Wrench back = wrench_in_base_about(w, sensor, point);
  EXPECT_LT((back.force_n - f).norm(), 1e-12);
  EXPECT_LT(back.torque_nm.norm(), 1e-12);
}

TEST(Wrench, ToolWrenchFromTheSensorReadingRecoversTheContactForce) {
  TaskPose tool;
  tool.position_m = Vec3(0.4, 0.1, 0.3);
  tool.rotation = Eigen::AngleAxisd(2.0, Vec3(1.0, 1.0, 0.0).normalized()).toRotationMatrix();
  Eigen::Isometry3d tool_in_sensor = Eigen::Isometry3d::Identity();
  tool_in_sensor.translation() = Vec3(0.0, 0.0, 0.15);
  Eigen::Isometry3d tool_pose = Eigen::Isometry3d::Identity();
  tool_pose.linear() = tool.rotation;
  tool_pose.translation() = tool.position_m;
  const Vec3 f(3.0, -1.0, 12.0);
  const Wrench reading = wrench_in_frame(f, tool.position_m, tool_pose * tool_in_sensor.inverse());
  EXPECT_GT(reading.torque_nm.norm(), 0.1);  // the lever is seen at the sensor
  TaskVector w;
  tool_wrench_from_sensor(reading, tool, tool_in_sensor, 6, w);
  EXPECT_LT((w.head<3>() - f).norm(), 1e-12);
  EXPECT_LT(w.tail<3>().norm(), 1e-12);
}

}  // namespace
}  // namespace motion::control
