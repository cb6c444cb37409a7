// docs/faults.md row 13: a streaming (jog) client that stops sending. After its deadline the
// reference ramps to zero velocity with the axis's deceleration, the event reports it, and the
// group stays enabled (a lost stream is not a fault).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "config/loader.hpp"
#include "daemon/assembly.hpp"
#include "rt/clock.hpp"
#include "tests/integration/scripted_task.hpp"

namespace motion {
namespace {

using test::ScriptedTask;

TEST(JogDeadline, StreamLossRampsToZeroAndReports) {
  config::Config cfg = config::load_embedded_default();
  cfg.program.enabled = false;
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  ScriptedTask task(*cycle);
  task.samples.reserve(4000);
  daemon::GroupCommand enable;
  enable.type = daemon::GroupCommand::Type::kEnable;
  daemon::GroupCommand jog;
  jog.type = daemon::GroupCommand::Type::kJog;
  jog.axis_mask = 0x1;  // shoulder only
  jog.velocity_rad_s[0] = 0.5;
  jog.deadline_ns = 200 * rt::kNanosPerMilli;
  const std::uint64_t jog_at = 100;
  task.script = {{10, enable}, {jog_at, jog}};
  rt::SimClock clock;
  rt::LoopConfig lc = daemon::loop_config(cfg, 0.0);
  rt::CycleLoop loop(clock, lc, task);
  loop.run();

  // The jog command is applied in its cycle; its deadline is 200 cycles later at 1 kHz.
  const std::uint64_t deadline_cycle = jog_at + 200;
  const double decel = cfg.axes[0].acceleration_limit_rad_s2;
  const auto ramp_cycles = static_cast<std::uint64_t>(std::ceil(0.5 / decel / 1e-3));
  bool reported = false;
  for (const auto& e : task.events) {
    if (e.code == rt::EventCode::kCommandDeadline) {
      reported = true;
      EXPECT_GE(e.cycle, deadline_cycle);
      EXPECT_LE(e.cycle, deadline_cycle + 1);
    }
    EXPECT_NE(e.severity, rt::Severity::kFault) << rt::event_name(e.code);
  }
  EXPECT_TRUE(reported);
  double peak = 0.0;
  for (const auto& s : task.samples) {
    if (s.cycle < deadline_cycle) peak = std::max(peak, s.reference_velocity_rad_s[0]);
    if (s.cycle > deadline_cycle + ramp_cycles + 1) {
      EXPECT_EQ(s.reference_velocity_rad_s[0], 0.0) << "cycle " << s.cycle;
      EXPECT_EQ(s.state, daemon::GroupState::kEnabled);
    }
    EXPECT_EQ(s.reference_velocity_rad_s[1], 0.0);  // the elbow was not addressed
  }
  EXPECT_NEAR(peak, 0.5, 1e-12);  // it reached the jog velocity before the deadline
}

}  // namespace
}  // namespace motion
