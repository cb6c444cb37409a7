// The motion commands an operator sends, through the real cycle on simulated time: a trajectory
// passes its waypoints at their times, one the limits cannot follow is refused in the cycle and
// nothing moves, a move keeps the bounds and shape it asks for, and set-law works only while
// the group is disabled.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "config/loader.hpp"
#include "daemon/assembly/assembly.hpp"
#include "rt/clock.hpp"
#include "tests/integration/scripted_task.hpp"

namespace motion {
namespace {

using daemon::GroupCommand;
using test::ScriptedTask;

constexpr double kPeriodS = 1e-3;  // the embedded default runs at 1 kHz

config::Config default_without_program() {
  config::Config cfg = config::load_embedded_default();
  cfg.program.enabled = false;
  return cfg;
}

GroupCommand command(GroupCommand::Type type, std::uint64_t sequence = 0) {
  GroupCommand c;
  c.type = type;
  c.sequence = sequence;
  return c;
}

// The cycle built from `cfg`, `script` played on simulated time up to `last_cycle`.
struct ScriptRun {
  std::unique_ptr<daemon::MotionCycle> cycle;
  std::unique_ptr<ScriptedTask> task;
};

ScriptRun play(const config::Config& cfg, std::vector<std::pair<std::uint64_t, GroupCommand>> script,
               std::uint64_t last_cycle) {
  ScriptRun r;
  r.cycle = daemon::build_motion_cycle(cfg);
  r.cycle->activate();
  r.task = std::make_unique<ScriptedTask>(*r.cycle);
  r.task->samples.reserve(last_cycle + 100);
  r.task->last_cycle = last_cycle;
  r.task->script = std::move(script);
  rt::SimClock clock;
  rt::CycleLoop loop(clock, daemon::loop_config(cfg, 0.0), *r.task);
  loop.run();
  return r;
}

const daemon::CycleSample* at_cycle(const ScriptedTask& task, std::uint64_t cycle) {
  for (const auto& s : task.samples) {
    if (s.cycle == cycle) return &s;
  }
  return nullptr;
}

std::vector<const rt::Event*> rejections(const ScriptedTask& task) {
  std::vector<const rt::Event*> out;
  for (const auto& e : task.events) {
    if (e.code == rt::EventCode::kCommandRejected) out.push_back(&e);
  }
  return out;
}

TEST(GroupMotionCommands, ATrajectoryPassesItsWaypointsAtTheirTimes) {
  const config::Config cfg = default_without_program();
  GroupCommand t = command(GroupCommand::Type::kTrajectory, 7);
  t.axis_mask = 0x3;
  t.waypoint_count = 2;
  t.waypoint_time_s[0] = 0.5;
  t.waypoint_rad[0] = {0.2, -0.1};
  t.waypoint_time_s[1] = 1.2;
  t.waypoint_rad[1] = {0.4, 0.3};
  const std::uint64_t at = 300;
  const ScriptRun run = play(cfg, {{10, command(GroupCommand::Type::kEnable)}, {at, t}}, 2000);
  const ScriptedTask& task = *run.task;

  EXPECT_TRUE(rejections(task).empty());
  const auto* start = at_cycle(task, at);
  const auto* first = at_cycle(task, at + 500);
  const auto* last = at_cycle(task, at + 1200);
  ASSERT_TRUE(start && first && last);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(first->reference_rad[i], t.waypoint_rad[0][i], 1e-9) << "axis " << i << " at 0.5 s";
    EXPECT_NEAR(last->reference_rad[i], t.waypoint_rad[1][i], 1e-9) << "axis " << i << " at 1.2 s";
    EXPECT_NEAR(last->reference_velocity_rad_s[i], 0.0, 1e-9) << "at rest at the end";
    // The arm follows: the law's following error stays small along the path.
    double worst = 0.0;
    for (const auto& s : task.samples) {
      if (s.cycle >= at && s.cycle <= at + 1200) worst = std::max(worst, std::abs(s.following_error_rad[i]));
    }
    EXPECT_LT(worst, 0.02) << "axis " << i;
  }
  // Within the axis limits all along, and the end is reported.
  for (const auto& s : task.samples) {
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(s.reference_velocity_rad_s[i]), cfg.axes[i].velocity_limit_rad_s * (1.0 + 1e-9));
    }
  }
  bool done = false;
  for (const auto& e : task.events) done = done || (e.code == rt::EventCode::kMotionDone && e.cycle >= at + 1200);
  EXPECT_TRUE(done);
}

TEST(GroupMotionCommands, ATrajectoryTheLimitsCannotFollowIsRefusedAndNothingMoves) {
  const config::Config cfg = default_without_program();
  GroupCommand t = command(GroupCommand::Type::kTrajectory, 9);
  t.axis_mask = 0x1;
  t.waypoint_count = 1;
  t.waypoint_time_s[0] = 0.1;
  t.waypoint_rad[0][0] = 2.0;  // 2 rad in 0.1 s: far beyond 3 rad/s
  const ScriptRun run = play(cfg, {{10, command(GroupCommand::Type::kEnable)}, {300, t}}, 800);
  const ScriptedTask& task = *run.task;

  const auto r = rejections(task);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0]->cycle, 300u);
  EXPECT_EQ(r[0]->value, 9.0) << "the command's sequence";
  EXPECT_EQ(r[0]->limit, -static_cast<double>(control::PlanStatus::kExceedsLimits)) << "why: the limits";
  const auto* before = at_cycle(task, 299);
  ASSERT_NE(before, nullptr);
  for (const auto& s : task.samples) {
    if (s.cycle < 300) continue;
    EXPECT_EQ(s.reference_rad[0], before->reference_rad[0]);
    EXPECT_EQ(s.reference_velocity_rad_s[0], 0.0);
  }
}

TEST(GroupMotionCommands, AMoveKeepsTheBoundAndShapeItAsksFor) {
  const config::Config cfg = default_without_program();
  for (const control::MotionShape shape :
       {control::MotionShape::kQuintic, control::MotionShape::kTrapezoid, control::MotionShape::kSCurve}) {
    GroupCommand m = command(GroupCommand::Type::kMove, 3);
    m.axis_mask = 0x1;
    m.target_rad[0] = 0.5;
    m.shape = shape;
    m.velocity_limit_rad_s = 0.2;  // well below the axis's 3 rad/s
    const ScriptRun run = play(cfg, {{10, command(GroupCommand::Type::kEnable)}, {300, m}}, 5500);
    const ScriptedTask& task = *run.task;

    EXPECT_TRUE(rejections(task).empty());
    double peak = 0.0;
    std::uint64_t arrived = 0;
    for (const auto& s : task.samples) {
      peak = std::max(peak, std::abs(s.reference_velocity_rad_s[0]));
      if (arrived == 0 && s.cycle > 300 && std::abs(s.reference_rad[0] - 0.5) < 1e-12 && s.reference_velocity_rad_s[0] == 0.0) {
        arrived = s.cycle;
      }
    }
    EXPECT_LE(peak, 0.2 * (1.0 + 1e-9)) << static_cast<int>(shape);
    ASSERT_GT(arrived, 0u) << static_cast<int>(shape);
    // 0.5 rad at no more than 0.2 rad/s takes at least 2.5 s; a trapezoid at that bound spends
    // most of its time at it (the axis accelerates at 10 rad/s²: 0.02 s ramps).
    const double took = static_cast<double>(arrived - 300) * kPeriodS;
    EXPECT_GE(took, 2.5 - kPeriodS) << static_cast<int>(shape);
    if (shape == control::MotionShape::kTrapezoid) {
      EXPECT_LT(took, 2.5 + 0.05);
    }
    if (shape == control::MotionShape::kQuintic) {
      EXPECT_NEAR(took, 15.0 * 0.5 / (8.0 * 0.2), 2 * kPeriodS);  // T = 15 D / (8 v)
    }
    EXPECT_NEAR(peak, 0.2, 1e-3) << "the bound is what limits each shape here";
  }
}

TEST(GroupMotionCommands, SetLawOnlyWhileDisabled) {
  config::Config cfg = default_without_program();
  cfg.groups[0].ctc.gains = {{30.0, 1.0}, {30.0, 1.0}};  // computed torque prepared beside PID
  ASSERT_EQ(daemon::prepared_laws(cfg, cfg.groups[0]),
            (std::vector<config::LawKind>{config::LawKind::kPid, config::LawKind::kCtc}));
  GroupCommand to_ctc = command(GroupCommand::Type::kSetLaw, 1);
  to_ctc.law_index = 1;
  GroupCommand to_ctc_again = to_ctc;
  to_ctc_again.sequence = 2;
  GroupCommand move = command(GroupCommand::Type::kMove, 3);
  move.axis_mask = 0x3;
  move.target_rad = {0.4, -0.4};
  const ScriptRun run = play(cfg,
                             {{10, command(GroupCommand::Type::kEnable)},
                              {300, to_ctc},  // enabled: refused
                              {400, command(GroupCommand::Type::kDisable)},
                              {1500, to_ctc_again},  // disabled: taken
                              {1600, command(GroupCommand::Type::kEnable)},
                              {2000, move}},
                             3500);
  const ScriptedTask& task = *run.task;

  const auto r = rejections(task);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0]->value, 1.0);
  EXPECT_EQ(r[0]->cycle, 300u);
  for (const auto& s : task.samples) {
    EXPECT_EQ(s.law, s.cycle < 1500 ? 0 : 1) << "cycle " << s.cycle;
  }
  // Computed torque tracks the move.
  const auto* end = at_cycle(task, 3500);
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(end->state, daemon::GroupState::kEnabled);
  EXPECT_NEAR(end->position_rad[0], 0.4, 5e-3);
  EXPECT_NEAR(end->position_rad[1], -0.4, 5e-3);
}

}  // namespace
}  // namespace motion
