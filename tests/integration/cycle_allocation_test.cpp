// docs/faults.md row 15: the whole cycle (simulated bus, safety, trajectory, law, limits, rings)
// runs 10⁶ cycles on simulated time with zero heap allocations, counted by the trap (a
// sanitizer build, whose runtime costs tens of times more per cycle, runs 10⁵), and every kind
// of command goes through the trapped cycle too.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "config/loader.hpp"
#include "control/laws/impedance_params.hpp"
#include "daemon/assembly/assembly.hpp"
#include "rt/clock.hpp"
#include "rt/sanitizer.hpp"
#include "tests/integration/scripted_task.hpp"
#include "tests/support/alloc_trap.hpp"
#include "tests/support/text.hpp"

namespace motion {
namespace {

/// Runs `task` on the simulated clock at `cfg`'s period until it stops, under the allocation
/// trap; returns the heap allocations seen.
std::uint64_t trapped_run(const config::Config& cfg, rt::CycleTask& task) {
  rt::SimClock clock;
  rt::CycleLoop loop(clock, daemon::loop_config(cfg, 0.0), task);
  test::AllocTrapScope trap;
  loop.run();
  return test::alloc_trap_count();
}

constexpr std::uint64_t kCycles = (MOTION_ASAN || MOTION_TSAN) ? 100'000 : 1'000'000;

TEST(CycleAllocation, LongRunWithoutHeapUse) {
  const config::Config cfg = config::load_embedded_default();
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  rt::SimClock clock;
  rt::LoopConfig loop_cfg = daemon::loop_config(cfg, 0.0);
  loop_cfg.shutdown_after_cycles = kCycles;
  rt::CycleLoop loop(clock, loop_cfg, *cycle);

  std::uint64_t allocations = 0;
  {
    test::AllocTrapScope trap;
    loop.run();
    allocations = test::alloc_trap_count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(loop.stats().cycles, kCycles);
  // The run was real work: the group tracked its program and finished its clean stop.
  EXPECT_EQ(cycle->group(0).state(), daemon::GroupState::kFinished);
  for (std::size_t i = 0; i < 2; ++i) {
    const double rms = cycle->group(0).rms_error(i);
    EXPECT_TRUE(std::isfinite(rms));
    EXPECT_GT(rms, 0.0);
  }
  EXPECT_GT(cycle->samples().dropped(), 0u);  // nobody drained the ring: it dropped, it did not grow
}

using daemon::GroupCommand;
using daemon::GroupState;

GroupCommand command(GroupCommand::Type type, std::uint64_t sequence) {
  GroupCommand c;
  c.type = type;
  c.sequence = sequence;
  return c;
}

GroupCommand move_to(std::uint64_t sequence, control::MotionShape shape, double shoulder_rad) {
  GroupCommand m = command(GroupCommand::Type::kMove, sequence);
  m.axis_mask = 0x1;
  m.target_rad[0] = shoulder_rad;
  m.shape = shape;
  m.velocity_limit_rad_s = 1.0;
  return m;
}

// Every kind of command an operator (or the e-stop input) can send, through the trapped cycle:
// the command path (ring, re-check, trajectory planning, law switch, gain swap, stops) must be
// as allocation-free as the steady state. Each command's effect is checked, so none was a no-op.
TEST(CycleAllocation, EveryCommandKindWithoutHeapUse) {
  std::string yaml(config::embedded_default_yaml());
  yaml = test::replace_once(yaml, "program:\n  enabled: true", "program:\n  enabled: false");
  // Computed torque prepared beside PID, for set-law.
  yaml = test::replace_once(yaml, "    pid:\n      anti_windup",
                  "    ctc:\n      gains:\n        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}\n"
                  "        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}\n    pid:\n      anti_windup");
  const config::Config cfg = config::load_string(yaml, "every_command.yaml");
  ASSERT_EQ(daemon::prepared_laws(cfg, cfg.groups[0]), (std::vector<config::LawKind>{config::LawKind::kPid, config::LawKind::kCtc}));

  GroupCommand trajectory = command(GroupCommand::Type::kTrajectory, 5);
  trajectory.axis_mask = 0x2;
  trajectory.waypoint_count = 2;
  trajectory.waypoint_time_s[0] = 0.5;
  trajectory.waypoint_rad[0][1] = 0.1;
  trajectory.waypoint_time_s[1] = 1.0;
  trajectory.waypoint_rad[1][1] = 0.2;
  GroupCommand jog = command(GroupCommand::Type::kJog, 6);
  jog.axis_mask = 0x1;
  jog.velocity_rad_s[0] = 0.2;
  jog.deadline_ns = 200 * rt::kNanosPerMilli;  // not renewed: the deadman stops it
  GroupCommand gains = command(GroupCommand::Type::kSetGains, 7);
  gains.axis_mask = 0x2;
  gains.gains = {200.0, 2000.0, 7.0, 0.0};
  GroupCommand to_ctc = command(GroupCommand::Type::kSetLaw, 11);
  to_ctc.law_index = 1;
  // An excitation: q̇ = 0.05 (cos ωt − cos 2ωt) on both axes, at rest at its start, one period of 1 s.
  GroupCommand excitation = command(GroupCommand::Type::kExcitation, 15);
  excitation.excitation.period_s = 1.0;
  excitation.excitation.dof = 2;
  excitation.excitation.harmonics = 2;
  for (std::size_t j = 0; j < 2; ++j) {
    excitation.excitation.a[j][0] = 0.05;
    excitation.excitation.a[j][1] = -0.05;
  }
  excitation.periods = 1;
  excitation.duration_s = 0.5;
  constexpr std::uint64_t kEnd = 11200;

  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  test::ScriptedTask task(*cycle);
  task.script = {{10, command(GroupCommand::Type::kEnable, 1)},
                 {300, move_to(2, control::MotionShape::kQuintic, 0.3)},
                 {1500, move_to(3, control::MotionShape::kTrapezoid, 0.0)},
                 {2700, move_to(4, control::MotionShape::kSCurve, 0.2)},
                 {3900, trajectory},
                 {5200, jog},
                 {5800, gains},
                 {6000, command(GroupCommand::Type::kQuickStop, 8)},
                 {6500, command(GroupCommand::Type::kEStop, 9)},
                 {6700, command(GroupCommand::Type::kFaultReset, 10)},
                 {6800, to_ctc},
                 {6900, command(GroupCommand::Type::kEnable, 12)},
                 {7300, move_to(13, control::MotionShape::kQuintic, 0.0)},
                 {8600, excitation},
                 {10300, command(GroupCommand::Type::kDisable, 14)}};
  task.last_cycle = kEnd;
  // What the task keeps is reserved up front: the only heap use the trap may see is the cycle's.
  task.samples.reserve(kEnd + 100);
  task.events.reserve(1000);
  EXPECT_EQ(trapped_run(cfg, task), 0u);
  cycle->deactivate();
  ASSERT_GE(task.samples.size(), kEnd);

  auto state_at = [&](std::uint64_t k) { return task.samples.at(k).state; };
  auto count = [&](rt::EventCode code) {
    return std::count_if(task.events.begin(), task.events.end(), [code](const rt::Event& e) { return e.code == code; });
  };
  for (const auto& e : task.events) EXPECT_NE(e.code, rt::EventCode::kCommandRejected) << "cycle " << e.cycle;
  EXPECT_EQ(state_at(290), GroupState::kEnabled);
  // Three moves, the trajectory, the move under computed torque and the excitation each reach their end.
  EXPECT_EQ(count(rt::EventCode::kMotionDone), 6);
  EXPECT_NEAR(task.samples.at(1490).reference_rad[0], 0.3, 1e-9);
  EXPECT_NEAR(task.samples.at(2690).reference_rad[0], 0.0, 1e-9);
  EXPECT_NEAR(task.samples.at(3890).reference_rad[0], 0.2, 1e-9);
  EXPECT_NEAR(task.samples.at(3900 + 1000).reference_rad[1], 0.2, 1e-9);
  // The jog moved the shoulder, then its deadman ramped it to rest.
  EXPECT_EQ(count(rt::EventCode::kCommandDeadline), 1);
  EXPECT_GT(task.samples.at(5390).reference_rad[0], 0.2 + 0.01);
  EXPECT_EQ(task.samples.at(5790).reference_velocity_rad_s[0], 0.0);
  EXPECT_EQ(count(rt::EventCode::kQuickStop), 1);
  EXPECT_EQ(state_at(6490), GroupState::kDisabled);
  EXPECT_EQ(count(rt::EventCode::kEStop), 1);
  EXPECT_EQ(state_at(6690), GroupState::kFault);
  EXPECT_EQ(state_at(6790), GroupState::kDisabled);
  EXPECT_EQ(task.samples.at(6790).law, 0);
  EXPECT_EQ(task.samples.at(6890).law, 1);
  EXPECT_EQ(state_at(7290), GroupState::kEnabled);
  EXPECT_NEAR(task.samples.at(8590).position_rad[0], 0.0, 5e-3);
  EXPECT_EQ(task.samples.at(8600 + 500 + 300).source, daemon::MotionSource::kExcitation);
  EXPECT_EQ(task.samples.at(10290).source, daemon::MotionSource::kHold);
  EXPECT_EQ(state_at(kEnd - 10), GroupState::kDisabled);
  // Each sample carries the drive's torque reading: on the simulated bus the torque it applied
  // since the last cycle, the command of the cycle before (none near its rating here).
  std::size_t measured = 0;
  for (std::size_t k = 1; k < task.samples.size(); ++k) {
    const daemon::CycleSample& s = task.samples[k];
    if (s.source != daemon::MotionSource::kExcitation || s.cycle != task.samples[k - 1].cycle + 1) continue;
    for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(s.torque_measured_nm[i], task.samples[k - 1].torque_nm[i]) << "cycle " << s.cycle;
    ++measured;
  }
  EXPECT_GT(measured, 900u);  // the excitation's period of 1 s
}

// The compliant cell's law: its preview windows, the force law and the release ramp run on the
// trapped thread while the program moves the gantry, a force target presses along z and its
// clear hands the axis back to the path.
TEST(CycleAllocation, CompliantForceLawWithoutHeapUse) {
  const config::Config cfg = config::load_file(std::string(MOTION_EXAMPLES_DIR) + "/compliant_gantry.yaml");
  constexpr std::uint64_t kEnd = 2500;
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  test::ScriptedTask task(*cycle);
  GroupCommand force = command(GroupCommand::Type::kForceTarget, 1);
  force.task_axis = 2;
  force.force_n = 40.0;
  GroupCommand clear = command(GroupCommand::Type::kForceClear, 2);
  clear.task_axis = 2;
  task.script = {{1000, force}, {1600, clear}, {2200, command(GroupCommand::Type::kDisable, 3)}};
  task.last_cycle = kEnd;
  task.samples.reserve(kEnd + 100);
  task.events.reserve(1000);
  EXPECT_EQ(trapped_run(cfg, task), 0u);
  cycle->deactivate();
  ASSERT_GE(task.samples.size(), kEnd);
  for (const auto& e : task.events) {
    EXPECT_NE(e.code, rt::EventCode::kCommandRejected) << "cycle " << e.cycle;
    EXPECT_NE(e.severity, rt::Severity::kFault) << rt::event_name(e.code) << " at cycle " << e.cycle;
  }
  EXPECT_EQ(task.samples.at(900).state, GroupState::kEnabled);
  EXPECT_EQ(task.samples.at(1100).force_target_n[2], 40.0);
  EXPECT_TRUE(std::isnan(task.samples.at(1700).force_target_n[2]));
  EXPECT_GT(cycle->group(0).rms_error(2), 0.0);  // the path moved z
  EXPECT_EQ(task.samples.at(kEnd - 10).state, GroupState::kDisabled);
}

// The delta-3's RT paths: the tool point's forward kinematics in every cycle, the program
// circle through the IK every cycle, and an operator's Cartesian line (its trajectory built in
// place in the cycle that takes it), all on the trapped thread.
class CartesianLineTask final : public rt::CycleTask {
 public:
  explicit CartesianLineTask(daemon::MotionCycle& cycle) : cycle_(cycle) {}
  bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& phases) noexcept override {
    if (t.cycle == 10) cycle_.commands().try_push(command(GroupCommand::Type::kEnable, 1));
    if (t.cycle == line_at && !samples.empty()) {
      // From rest where the reference stands, as the command check hands it over.
      GroupCommand c = command(GroupCommand::Type::kCartesianMove, 2);
      c.cartesian_target_m = target_m;
      c.duration_s = 1.0;
      for (std::size_t i = 0; i < 3; ++i) c.checked_from_rad[i] = samples.back().reference_rad[i];
      cycle_.commands().try_push(c);
    }
    const bool more = cycle_.run_cycle(t, phases);
    daemon::CycleSample s;
    while (cycle_.samples().try_pop(s)) samples.push_back(s);
    rt::Event e;
    while (cycle_.events().pop(e)) events.push_back(e);
    return more && t.cycle < last_cycle;
  }
  std::uint64_t line_at = 500;
  std::uint64_t last_cycle = 2500;
  std::array<double, 3> target_m{0.03, 0.02, -0.5};
  std::vector<daemon::CycleSample> samples;
  std::vector<rt::Event> events;

 private:
  daemon::MotionCycle& cycle_;
};

TEST(CycleAllocation, DeltaCircleAndCartesianLineWithoutHeapUse) {
  const std::string example = std::string(MOTION_EXAMPLES_DIR) + "/delta_circle.yaml";
  {
    const config::Config cfg = config::load_file(example);
    auto cycle = daemon::build_motion_cycle(cfg);
    cycle->activate();
    test::ScriptedTask task(*cycle);
    task.last_cycle = 9000;  // the approach, the dwell and most of a revolution
    task.samples.reserve(task.last_cycle + 100);
    task.events.reserve(1000);
    EXPECT_EQ(trapped_run(cfg, task), 0u);
    cycle->deactivate();
    ASSERT_GE(task.samples.size(), task.last_cycle);
    const auto on_circle = std::count_if(task.samples.begin(), task.samples.end(),
                                         [](const auto& s) { return s.source == daemon::MotionSource::kCartesian; });
    EXPECT_GT(on_circle, 5000);
    EXPECT_TRUE(task.samples.back().tcp_valid);
  }
  {
    std::string yaml = test::read_all(example);
    yaml = test::replace_once(yaml, "program:\n  group: delta", "program:\n  enabled: false\n  group: delta");
    const config::Config cfg = config::load_string(yaml, example);
    auto cycle = daemon::build_motion_cycle(cfg);
    cycle->activate();
    CartesianLineTask task(*cycle);
    task.samples.reserve(task.last_cycle + 100);
    task.events.reserve(1000);
    EXPECT_EQ(trapped_run(cfg, task), 0u);
    cycle->deactivate();
    ASSERT_GE(task.samples.size(), task.last_cycle);
    for (const auto& e : task.events) EXPECT_NE(e.code, rt::EventCode::kCommandRejected) << "cycle " << e.cycle << " why " << e.limit;
    EXPECT_EQ(task.samples.at(task.line_at + 10).source, daemon::MotionSource::kCartesian);
    EXPECT_EQ(task.samples.back().source, daemon::MotionSource::kHold);  // the line ended
    const auto& last = task.samples.back();
    ASSERT_TRUE(last.tcp_valid);
    // At rest the law's model (b) holds gravity exactly and friction is zero: what is left is
    // the encoder's quantum through J, far below a millimetre.
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(last.tcp_m[k], task.target_m[k], 1e-3) << k;
  }
}

// The Cartesian impedance's RT paths on the UR5 pressing on the table: the contact plant and the
// F/T sensor in the bus, the sensed wrench into the law every cycle, and each impedance command
// kind, accepted and refused, on the trapped thread.
TEST(CycleAllocation, ImpedanceContactAndItsCommandsWithoutHeapUse) {
  const config::Config cfg = config::load_file(std::string(MOTION_EXAMPLES_DIR) + "/ur5_impedance.yaml");
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  test::ScriptedTask task(*cycle);
  const auto at = [&task](std::uint64_t when, GroupCommand c) { task.script.emplace_back(when, c); };
  GroupCommand gains = command(GroupCommand::Type::kImpedanceGains, 1);
  gains.task_axis = 2;
  gains.stiffness = 1500.0;
  gains.damping = 94.0;
  at(4000, gains);
  GroupCommand too_stiff = gains;  // sqrt(2e6 / 3) T = 0.82: beyond the discrete-time rule
  too_stiff.sequence = 2;
  too_stiff.stiffness = 2e6;
  at(4500, too_stiff);
  GroupCommand force = command(GroupCommand::Type::kForceTarget, 3);
  force.task_axis = 2;
  force.force_n = 12.0;
  at(5000, force);
  GroupCommand too_hard = force;  // far beyond what the joints' torque limits hold
  too_hard.sequence = 4;
  too_hard.force_n = 1e5;
  at(5500, too_hard);
  GroupCommand clear = command(GroupCommand::Type::kForceClear, 5);
  clear.task_axis = 2;
  at(6000, clear);
  task.last_cycle = 7000;
  task.samples.reserve(task.last_cycle + 100);
  task.events.reserve(1000);
  EXPECT_EQ(trapped_run(cfg, task), 0u);
  cycle->deactivate();
  ASSERT_GE(task.samples.size(), task.last_cycle);
  std::vector<double> rejected;  // the sequence numbers refused, and why
  for (const auto& e : task.events) {
    EXPECT_NE(e.severity, rt::Severity::kFault) << rt::event_name(e.code) << " at cycle " << e.cycle;
    if (e.code == rt::EventCode::kCommandRejected) rejected.push_back(e.value);
    if (e.code == rt::EventCode::kCommandRejected && e.value == 2.0) {
      EXPECT_EQ(e.limit, -300.0 - static_cast<double>(control::ImpedanceCheck::kTooFastForPeriod));
    }
    if (e.code == rt::EventCode::kCommandRejected && e.value == 4.0) {
      EXPECT_EQ(e.limit, -300.0 - static_cast<double>(control::ImpedanceCheck::kBeyondTorqueLimits));
    }
  }
  EXPECT_EQ(rejected, (std::vector<double>{2.0, 4.0}));
  EXPECT_TRUE(task.samples.at(5200).impedance);
  EXPECT_EQ(task.samples.at(5200).force_target_n[2], 12.0);
  EXPECT_EQ(task.samples.at(5700).force_target_n[2], 12.0);  // the refused target changed nothing
  EXPECT_TRUE(std::isnan(task.samples.at(6200).force_target_n[2]));
  EXPECT_GT(task.samples.at(5200).wrench[2], 1.0);  // pressing on the table, as the sensor says
}

TEST(AllocTrap, CountsAllocationsOfTheArmedThread) {
  test::arm_alloc_trap();
  // The escapes keep the compiler from eliding the pairs (it may, for new/delete and malloc/free).
  auto* p = new int(3);
  asm volatile("" : : "r"(p) : "memory");
  delete p;
  void* m = std::malloc(16);
  asm volatile("" : : "r"(m) : "memory");
  std::free(m);
  EXPECT_EQ(test::disarm_alloc_trap(), 2u);
}

}  // namespace
}  // namespace motion
