// The master against a simulated segment on simulated time: bring-up (scan, addresses, SII, ESM,
// PDO mapping by SDO, SM/FMMU, DC), the cycle up to OP, CSP tracking, and every fault with the
// bound the protocol gives it, counted in cycles.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "drivers/cia402/drive_state.hpp"
#include "rt/latest_value.hpp"
#include "tests/support/alloc_trap.hpp"
#include "tests/unit/ethercat/ethercat_rig.hpp"

namespace motion::drivers::ethercat {
namespace {

using cia402::DriveState;
using test::Rig;

bool all_enabled(const Rig& r) {
  for (std::size_t i = 0; i < r.image.axis_count; ++i) {
    if (cia402::decode_state(r.image.feedback[i].statusword) != DriveState::kOperationEnabled) return false;
  }
  return r.image.axis_count > 0;
}

TEST(EthercatBus, BringUpWritesTheConfiguredMappingAndReachesOp) {
  Rig r(3, OperatingMode::kCyclicSyncTorque);
  r.start();
  EXPECT_EQ(r.bus->phase(), StartupPhase::kPreOp);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.bus->slave(i).station, 0x1001 + i);
    EXPECT_EQ(r.bus->slave(i).sii.vendor_id, 0x00000C0Du);
    EXPECT_EQ(r.segment.slave(i).state(), AlState::kPreOp);
    // What the master wrote by SDO is what the drive now holds.
    const auto rx = EthercatBus::default_rx_objects(OperatingMode::kCyclicSyncTorque);
    EXPECT_EQ(r.bus->sdo_read(i, 0x1600, 0), rx.size());
    EXPECT_EQ(r.bus->sdo_read(i, 0x1600, 3), 0x60710010u);
    EXPECT_EQ(r.bus->sdo_read(i, 0x1C12, 1), 0x1600u);
    EXPECT_EQ(r.bus->sdo_read(i, 0x1C13, 1), 0x1A00u);
    EXPECT_EQ(r.bus->sdo_read(i, 0x1C32, 1), 2u) << "DC SYNC0 synchronous";
    EXPECT_EQ(r.bus->sdo_read(i, 0x6060, 0), 10u);
  }
  // Before OP the cycle exchanges frames but the bus is not yet ready: never kOk.
  bool ok_before_op = false;
  long cycles = 0;
  for (; cycles < 2000 && !r.bus->operational() && r.bus->phase() != StartupPhase::kFailed; ++cycles) {
    r.cycle();
    ok_before_op = ok_before_op || (r.status == BusStatus::kOk && !r.bus->operational());
  }
  EXPECT_FALSE(ok_before_op);
  ASSERT_TRUE(r.bus->operational()) << startup_phase_name(r.bus->phase());
  // SYNC0 lead (20 ms) + the lock's dc_lock_cycles + a few frames' round trips of ESM requests.
  const long lead = r.params.sync0_lead_ns / r.params.period_ns;
  EXPECT_LE(cycles, lead + static_cast<long>(r.params.dc_lock_cycles) + 10);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(r.segment.slave(i).state(), AlState::kOp);
  EXPECT_EQ(r.events.size(), 0u);
  for (int k = 0; k < 20; ++k) r.cycle();
  EXPECT_TRUE(all_enabled(r)) << "shutdown, switch on, enable: a handful of cycles in OP";
  EXPECT_EQ(r.status, BusStatus::kOk);
  EXPECT_EQ(r.bus->diagnostics().frames_lost, 0u);
}

TEST(EthercatBus, CspFollowsTheTargetThroughTheProcessImage) {
  Rig r(2);
  r.on_command = [](Rig& g) {
    for (std::size_t i = 0; i < 2; ++i) {
      if (cia402::decode_state(g.image.feedback[i].statusword) == DriveState::kOperationEnabled) {
        g.image.command[i].target_position_rad = 0.5 * std::sin(2.0 * M_PI * rt::to_seconds(g.t_k % rt::kNanosPerSecond));
      }
    }
  };
  r.start();
  ASSERT_GE(r.run_to_op(), 0);
  double worst = 0.0;
  for (int k = 0; k < 1500; ++k) {
    r.cycle();
    if (k > 500) {
      for (std::size_t i = 0; i < 2; ++i) {
        // The drive applies a target at the next SYNC0 and reports at the one after: two cycles.
        const double ref = 0.5 * std::sin(2.0 * M_PI * rt::to_seconds((r.t_k - 3 * r.params.period_ns) % rt::kNanosPerSecond));
        worst = std::max(worst, std::abs(r.image.feedback[i].position_rad - ref));
      }
    }
  }
  // 0.5 rad at 1 Hz moves π rad/s at most: one cycle of it is 3.1 mrad; allow the drive's own lag.
  EXPECT_LT(worst, 0.02);
  EXPECT_TRUE(r.image.feedback[0].fresh);
  EXPECT_EQ(r.events.size(), 0u);
}

// CSV: the default mapping carries 60FFh, and the drive's own PI velocity loop (integral action:
// no steady error against its friction) holds the commanded speed; the position it reports then
// advances by v·Δt.
TEST(EthercatBus, CsvHoldsTheTargetVelocityThroughTheProcessImage) {
  Rig r(2, OperatingMode::kCyclicSyncVelocity);
  r.on_command = [](Rig& g) {
    for (std::size_t i = 0; i < 2; ++i) {
      const bool on = cia402::decode_state(g.image.feedback[i].statusword) == DriveState::kOperationEnabled;
      g.image.command[i].target_velocity_rad_s = on ? 2.0 : 0.0;
    }
  };
  r.start();
  ASSERT_GE(r.run_to_op(), 0);
  // 1.5 s: many times the PI's integral time kp/ki = 3.1/60 s.
  for (int k = 0; k < 1500; ++k) r.cycle();
  std::array<double, 2> q0{};
  for (std::size_t i = 0; i < 2; ++i) q0[i] = r.image.feedback[i].position_rad;
  const int n = 500;
  for (int k = 0; k < n; ++k) r.cycle();
  const double dt = n * rt::to_seconds(r.params.period_ns);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.image.feedback[i].mode_display, OperatingMode::kCyclicSyncVelocity) << i;
    EXPECT_NEAR(r.image.feedback[i].velocity_rad_s, 2.0, 0.01 * 2.0) << i;
    EXPECT_NEAR(r.image.feedback[i].position_rad - q0[i], 2.0 * dt, 0.01 * 2.0 * dt) << i;
  }
  EXPECT_EQ(r.events.size(), 0u);
}

TEST(EthercatBus, StartUpRepeatsWhatALostFrameCarried) {
  // Frame 1 carries the SYNC0 start and is lost; its repeat (frame 2) confirms it, and frame 3, with
  // the SAFE-OP request, is lost too. Without the repeats start-up would wait for ever.
  ecatsim::SegmentParams sp;
  Rig r(2, OperatingMode::kCyclicSyncPosition, sp);
  r.start();
  r.segment.faults().drop_from = 1;
  r.segment.faults().drop_count = 1;
  r.cycle();
  r.cycle();
  EXPECT_EQ(r.bus->phase(), StartupPhase::kSync0Requested) << "SYNC0 asked for again after the loss";
  r.segment.faults().drop_from = r.segment.cyclic_frames() + 1;  // frame 3: the SAFE-OP request
  ASSERT_GE(r.run_to_op(), 0) << startup_phase_name(r.bus->phase());
  EXPECT_GE(r.bus->diagnostics().frames_lost, 2u);
}

TEST(EthercatBus, LostFramesFaultAfterTheLimitInARow) {
  ecatsim::SegmentParams sp;
  Rig r(2, OperatingMode::kCyclicSyncPosition, sp);
  r.start();
  ASSERT_GE(r.run_to_op(), 0);
  for (int k = 0; k < 10; ++k) r.cycle();
  // Two lost frames: degraded, no fault (limit 3).
  const std::uint64_t now = r.segment.cyclic_frames();
  r.segment.faults().drop_from = now + 1;
  r.segment.faults().drop_count = 2;
  const std::uint64_t k0 = r.k;
  for (int k = 0; k < 6; ++k) r.cycle();
  EXPECT_EQ(r.events.count(rt::EventCode::kFrameLost), 0u);
  EXPECT_EQ(r.bus->diagnostics().frames_lost, 2u);
  // Now three: the fault comes in the cycle that misses the third, no sooner, no later.
  r.segment.faults().drop_from = r.segment.cyclic_frames() + 1;
  r.segment.faults().drop_count = 1000;
  const std::uint64_t first_lost_sent = r.k;  // this cycle's transmit sends the first lost frame
  for (int k = 0; k < 10; ++k) r.cycle();
  const auto* e = r.events.first(rt::EventCode::kFrameLost);
  ASSERT_NE(e, nullptr);
  // Sent in cycle c, missed in receive() of c+1; the third missing is seen in c+3.
  EXPECT_EQ(e->cycle, first_lost_sent + r.params.lost_frame_limit);
  EXPECT_EQ(e->value, r.params.lost_frame_limit);
  EXPECT_EQ(r.status, BusStatus::kFault);
  (void)k0;
}

TEST(EthercatBus, WrongWorkingCounterFaultsAfterTheLimitAndFeedbackIsNeverFresh) {
  Rig r(2);
  r.start();
  ASSERT_GE(r.run_to_op(), 0);
  for (int k = 0; k < 5; ++k) r.cycle();
  r.segment.faults().wrong_wkc_from = r.segment.cyclic_frames() + 1;
  r.segment.faults().wrong_wkc_count = 1;
  r.cycle();
  r.cycle();
  EXPECT_FALSE(r.image.feedback[0].fresh) << "one wrong WKC: that cycle's inputs are not used";
  EXPECT_EQ(r.status, BusStatus::kDegraded);
  r.cycle();
  EXPECT_TRUE(r.image.feedback[0].fresh);
  r.segment.faults().wrong_wkc_from = r.segment.cyclic_frames() + 1;
  r.segment.faults().wrong_wkc_count = 100;
  const std::uint64_t first = r.k;
  for (int k = 0; k < 8; ++k) r.cycle();
  const auto* e = r.events.first(rt::EventCode::kWorkingCounter);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->cycle, first + r.params.wkc_error_limit);
  EXPECT_EQ(e->limit, 3.0 * 2) << "expected: +3 per slave in OP";
  EXPECT_EQ(e->value, 3.0) << "slave 0 took no part";
}

TEST(EthercatBus, SlaveLeavingOpIsAFaultNamingItAndItsAlCode) {
  Rig r(3);
  r.start();
  ASSERT_GE(r.run_to_op(), 0);
  for (int k = 0; k < 5; ++k) r.cycle();
  r.segment.faults().safe_op_at = r.segment.cyclic_frames() + 1;
  r.segment.faults().safe_op_slave = 2;
  r.segment.faults().safe_op_code = al_code::kSyncManagerWatchdog;
  const std::uint64_t sent = r.k;
  for (int k = 0; k < 4; ++k) r.cycle();
  const auto* e = r.events.first(rt::EventCode::kSlaveStateChange);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->cycle, sent + 1) << "seen in the frame that first passes the slave in SAFE-OP";
  EXPECT_EQ(e->axis, 2);
  EXPECT_EQ(static_cast<int>(e->value), static_cast<int>(AlState::kSafeOp) | kAlErrorFlag);
  EXPECT_EQ(static_cast<std::uint16_t>(e->limit), al_code::kSyncManagerWatchdog);
  EXPECT_EQ(r.status, BusStatus::kFault);
}

TEST(EthercatBus, DriveFaultArrivesWithItsEmergencyBytes) {
  Rig r(2);
  r.start();
  ASSERT_GE(r.run_to_op(), 0);
  for (int k = 0; k < 20; ++k) r.cycle();
  ASSERT_TRUE(all_enabled(r));
  r.segment.faults().drive_fault_at = r.segment.cyclic_frames() + 1;
  r.segment.faults().drive_fault_slave = 1;
  const std::uint64_t sent = r.k;
  for (int k = 0; k < 6; ++k) r.cycle();
  const auto* f = r.events.first(rt::EventCode::kDriveFault);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->axis, 1);
  // The statusword's fault travels in the process data of the frame after the fault (one SYNC0).
  EXPECT_LE(f->cycle, sent + 3);
  const auto* m = r.events.first(rt::EventCode::kEmergency);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->axis, 1);
  EXPECT_EQ(m->raw_len, 8u);
  EXPECT_EQ(m->raw[0] | (m->raw[1] << 8), 0x4310);
  // Mailbox-full bit in one frame, the mailbox read in the next: two cycles after the statusword.
  EXPECT_LE(m->cycle, f->cycle + 2);
}

TEST(EthercatBus, MismatchingIdentityIsRefusedByPosition) {
  ecatsim::SegmentParams sp;
  ecatsim::SlaveIdentity other;
  other.product_code = 0x0000BEEF;
  sp.identity_overrides.emplace_back(1, other);
  Rig r(3, OperatingMode::kCyclicSyncPosition, sp);
  r.params.axes[1].origin = "two_drives.yaml:12:5";
  r.make_bus();
  try {
    r.bus->activate();
    FAIL() << "a foreign slave was accepted";
  } catch (const std::runtime_error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("position 1"), std::string::npos) << w;
    EXPECT_NE(w.find("0x0000BEEF"), std::string::npos) << w;
    EXPECT_NE(w.find("two_drives.yaml:12:5"), std::string::npos) << w;
  }
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(r.segment.slave(i).state(), AlState::kInit) << "nothing configured";
}

TEST(EthercatBus, WrongSlaveCountIsRefusedBeforeAnythingIsConfigured) {
  Rig r(2);
  r.params.axes.push_back(r.params.axes[1]);
  r.params.axes[2].position = 2;
  r.make_bus();
  EXPECT_THROW(r.bus->activate(), std::runtime_error);
}

// The common diagnostics block against what the segment saw: every frame sent but the one in
// flight came back or was lost; the slaves' AL states; the phase error counted from OP on, one
// sample per returned frame, its mean the lock's own.
TEST(EthercatBus, DiagnosticsBlockAccountsForEveryFrameAndTheOpPhaseError) {
  Rig r(2);
  r.start();
  ASSERT_GE(r.run_to_op(), 0);
  const std::uint64_t returned_at_op = r.bus->diagnostics().frames_returned;
  for (int k = 0; k < 50; ++k) r.cycle();
  r.segment.faults().drop_from = r.segment.cyclic_frames() + 1;
  r.segment.faults().drop_count = 2;
  for (int k = 0; k < 50; ++k) r.cycle();
  rt::BusDiagnostics d;
  r.bus->fill_diagnostics(d);
  EXPECT_TRUE(d.reported);
  EXPECT_EQ(d.frames_received + d.frames_lost + 1, d.frames_sent) << "each frame back or lost, but the one in flight";
  EXPECT_GE(d.frames_lost, 2u);
  EXPECT_EQ(d.max_lost_in_row, 2u);
  EXPECT_EQ(d.wkc_errors, 0u);
  ASSERT_EQ(d.slave_count, 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(al_state_of(d.slave_state[i]), AlState::kOp) << i;
    EXPECT_EQ(d.slave_state_code[i], al_code::kNoError) << i;
  }
  ASSERT_TRUE(d.dc);
  EXPECT_EQ(d.dc_phase_error.count(), d.frames_received - returned_at_op) << "from OP on, one sample per returned frame";
  EXPECT_NEAR(d.dc_phase_error.mean(), r.bus->dc_lock().mean_error_ns(), 0.5) << "whole-ns samples of the lock's own";
  EXPECT_LT(d.dc_phase_error.max_abs(), r.params.dc_lock_threshold_ns) << "locked as OP required";
  EXPECT_EQ(d.dc_lock_restarts, 0u);
}

TEST(EthercatBus, CycleAllocatesNothing) {
  Rig r(2);
  r.start();
  ASSERT_GE(r.run_to_op(), 0);
  for (int k = 0; k < 10; ++k) r.cycle();
  test::Events ev;
  auto diagnostics = std::make_unique<rt::LatestValue<rt::BusDiagnostics>>();
  std::uint64_t allocs = 0;
  {
    motion::test::AllocTrapScope trap;
    for (int k = 0; k < 2000; ++k) {
      const rt::Nanos mono = r.bus->mono_of(r.t_k);
      if (mono > r.clock.now()) r.clock.advance(mono - r.clock.now());
      r.bus->receive(r.t_k, r.image, ev);
      // What the motion cycle does with the bus's figures: into a triple buffer's slot, published.
      r.bus->fill_diagnostics(diagnostics->write_slot());
      diagnostics->publish();
      r.bus->transmit(r.t_k, r.image, ev);
      r.t_k += r.params.period_ns;
    }
    allocs = motion::test::alloc_trap_count();
  }
  EXPECT_EQ(allocs, 0u);
  rt::BusDiagnostics out;
  ASSERT_TRUE(diagnostics->read(out));
  EXPECT_GT(out.dc_phase_error.count(), 2000u) << "the copy the non-RT side reads holds the cycle's samples";
}

}  // namespace
}  // namespace motion::drivers::ethercat
