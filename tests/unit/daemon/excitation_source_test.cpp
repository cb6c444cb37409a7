// The excitation command in the reference generator: a quintic move to the series' start, then
// the Fourier series itself in closed form, then at rest on its start again; refusals of series
// the cycle cannot join smoothly; and no heap use on the way (the allocation trap).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "daemon/cycle/reference_generator.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::daemon {
namespace {

constexpr rt::Nanos kPeriod = rt::kNanosPerMilli;

struct Events final : rt::EventSink {
  int motion_done = 0;
  int other = 0;
  void post(rt::Severity, rt::EventCode code, int, double, double, const std::uint8_t*, std::size_t) noexcept override {
    if (code == rt::EventCode::kMotionDone) {
      ++motion_done;
    } else {
      ++other;
    }
  }
};

GroupParams two_axes() {
  GroupParams p;
  p.name = "arm";
  p.dof = 2;
  for (std::size_t i = 0; i < 2; ++i) {
    AxisLimits& l = p.limits[i];
    l.position_min_rad = -3.0;
    l.position_max_rad = 3.0;
    l.velocity_rad_s = 3.0;
    l.acceleration_rad_s2 = 20.0;
    l.jerk_rad_s3 = 1e4;
  }
  return p;
}

/// Two joints, three harmonics, the last of each chosen so that the series starts at rest.
control::FourierSeries series() {
  control::FourierSeries s;
  s.period_s = 2.0;
  s.dof = 2;
  s.harmonics = 3;
  s.offset_rad = {0.3, -0.2};
  const double a[2][2] = {{0.5, -0.2}, {-0.3, 0.4}}, b[2][2] = {{0.2, 0.3}, {-0.4, 0.1}};
  for (std::size_t j = 0; j < 2; ++j) {
    s.a[j][0] = a[j][0];
    s.a[j][1] = a[j][1];
    s.b[j][0] = b[j][0];
    s.b[j][1] = b[j][1];
    // q̇(0) = Σ a_l = 0 and q̈(0) = ω Σ l b_l = 0.
    s.a[j][2] = -(a[j][0] + a[j][1]);
    s.b[j][2] = -(b[j][0] + 2.0 * b[j][1]) / 3.0;
  }
  return s;
}

GroupCommand excitation_command(const control::FourierSeries& s, std::uint32_t periods) {
  GroupCommand c;
  c.type = GroupCommand::Type::kExcitation;
  c.excitation = s;
  c.periods = periods;
  c.duration_s = 1.0;  // well within the limits for this distance: the quintic takes exactly this
  return c;
}

struct Rig {
  GroupParams params = two_axes();
  ReferenceGenerator generator{params};
  Events events;
  rt::CycleTiming timing;
  Rig() {
    control::JointState rest;
    rest.resize(2);
    generator.start_from(rest);
    timing.period_ns = kPeriod;
  }
  void step() {
    timing.cycle += 1;
    timing.t_k += kPeriod;
    generator.step(timing, events);
  }
};

TEST(ExcitationSource, MovesToTheStartThenPlaysTheSeriesInClosedForm) {
  Rig rig;
  const control::FourierSeries s = series();
  ASSERT_TRUE(s.at_rest_at_start());
  control::PlanStatus status = control::PlanStatus::kOk;
  const rt::Nanos t0 = rig.timing.t_k;
  ASSERT_EQ(rig.generator.excitation(excitation_command(s, 2), t0, status), CommandResult::kAccepted);
  const rt::Nanos series_start = t0 + rt::kNanosPerSecond;
  const rt::Nanos series_end = series_start + 2 * rt::from_seconds(s.period_s);
  control::JointReference expected, previous = rig.generator.reference();
  int move_cycles = 0, series_cycles = 0;
  while (rig.timing.t_k < series_end + 10 * kPeriod) {
    rig.step();
    const control::JointReference& r = rig.generator.reference();
    const rt::Nanos t = rig.timing.t_k;
    if (t < series_start) {
      EXPECT_EQ(rig.generator.source(), MotionSource::kMove) << t;
      ++move_cycles;
    } else if (t < series_end) {
      EXPECT_EQ(rig.generator.source(), MotionSource::kExcitation) << t;
      s.sample(rt::to_seconds(t - series_start), expected);
      EXPECT_LT((r.position - expected.position).cwiseAbs().maxCoeff(), 1e-12) << t;
      EXPECT_LT((r.velocity - expected.velocity).cwiseAbs().maxCoeff(), 1e-12) << t;
      EXPECT_LT((r.acceleration - expected.acceleration).cwiseAbs().maxCoeff(), 1e-12) << t;
      ++series_cycles;
    } else {
      EXPECT_EQ(rig.generator.source(), MotionSource::kHold) << t;
    }
    // Continuous position, velocity and acceleration through the join and the end: no step
    // larger than the limits allow in one cycle (jerk is not bounded at the join).
    const double dt = rt::to_seconds(kPeriod);
    for (Eigen::Index i = 0; i < 2; ++i) {
      const AxisLimits& l = rig.params.limits[static_cast<std::size_t>(i)];
      EXPECT_LE(std::abs(r.position[i] - previous.position[i]), l.velocity_rad_s * dt + 1e-12) << t;
      EXPECT_LE(std::abs(r.velocity[i] - previous.velocity[i]), l.acceleration_rad_s2 * dt + 1e-12) << t;
    }
    previous = r;
  }
  EXPECT_EQ(move_cycles, 999);  // the cycle at 1 s is the series' first
  EXPECT_EQ(series_cycles, 4000);
  EXPECT_EQ(rig.events.motion_done, 1);
  EXPECT_EQ(rig.events.other, 0);
  // At rest on the series' start, where each period ends.
  s.sample(0.0, expected);
  EXPECT_LT((rig.generator.reference().position - expected.position).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(rig.generator.reference().velocity.cwiseAbs().maxCoeff(), 0.0);
}

TEST(ExcitationSource, RefusesWhatCannotJoinSmoothlyAndKeepsTheReference) {
  Rig rig;
  control::PlanStatus status = control::PlanStatus::kOk;
  control::FourierSeries moving = series();
  moving.a[0][2] += 0.1;  // q̇(0) ≠ 0: a rest-to-rest move could not join it
  EXPECT_EQ(rig.generator.excitation(excitation_command(moving, 1), 0, status), CommandResult::kPlanFailed);
  EXPECT_EQ(status, control::PlanStatus::kInvalidInput);
  control::FourierSeries three = series();
  three.dof = 3;  // not the group's size
  EXPECT_EQ(rig.generator.excitation(excitation_command(three, 1), 0, status), CommandResult::kPlanFailed);
  control::FourierSeries nan = series();
  nan.b[1][0] = std::nan("");
  EXPECT_EQ(rig.generator.excitation(excitation_command(nan, 1), 0, status), CommandResult::kPlanFailed);
  EXPECT_EQ(rig.generator.excitation(excitation_command(series(), 0), 0, status), CommandResult::kPlanFailed);
  EXPECT_EQ(rig.generator.source(), MotionSource::kHold);
  EXPECT_EQ(rig.generator.reference().position.cwiseAbs().maxCoeff(), 0.0);
  // One at a time: a second excitation while the first runs is busy.
  ASSERT_EQ(rig.generator.excitation(excitation_command(series(), 1), 0, status), CommandResult::kAccepted);
  rig.step();
  EXPECT_EQ(rig.generator.excitation(excitation_command(series(), 1), rig.timing.t_k, status), CommandResult::kBusy);
}

TEST(ExcitationSource, AStopDuringTheMoveDropsTheSeries) {
  Rig rig;
  control::PlanStatus status = control::PlanStatus::kOk;
  ASSERT_EQ(rig.generator.excitation(excitation_command(series(), 1), 0, status), CommandResult::kAccepted);
  for (int k = 0; k < 300; ++k) rig.step();
  rig.generator.stop();
  for (int k = 0; k < 4000; ++k) {
    rig.step();
    EXPECT_NE(rig.generator.source(), MotionSource::kExcitation);
  }
  EXPECT_EQ(rig.generator.source(), MotionSource::kHold);
}

TEST(ExcitationSource, RunsWithoutHeapUse) {
  Rig rig;
  control::PlanStatus status = control::PlanStatus::kOk;
  const GroupCommand c = excitation_command(series(), 3);
  test::arm_alloc_trap();
  const CommandResult result = rig.generator.excitation(c, rig.timing.t_k, status);
  for (int k = 0; k < 8000; ++k) rig.step();
  EXPECT_EQ(test::disarm_alloc_trap(), 0u);
  EXPECT_EQ(result, CommandResult::kAccepted);
  EXPECT_EQ(rig.events.motion_done, 1);
}

}  // namespace
}  // namespace motion::daemon
