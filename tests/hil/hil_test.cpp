// vcan hardware-in-loop scenarios, run inside user-mode Linux by run_hil.sh. Each test starts
// motion-drive-sim nodes and candump, drives them with the CAN master under test, and checks the
// reaction and its cycle bound from the event log, the per-cycle record and the candump log.
#include <gtest/gtest.h>

#include <dirent.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/sdo_channel.hpp"
#include "drivers/canopen/socket_can_port.hpp"
#include "tests/hil/hil_fixture.hpp"

namespace motion::hil {
namespace {

using drivers::BusStatus;
using drivers::OperatingMode;
using drivers::canopen::CanOpenBus;
using drivers::canopen::SocketCanPort;
using drivers::cia402::DriveState;
using drivers::cia402::Goal;
using namespace std::chrono_literals;


TEST_F(Hil, BootOfThreeNodes) {
  sim({1, 2, 3});  // one process serving three node ids
  auto b = bus(bus_params({1, 2, 3}, OperatingMode::kCyclicSyncPosition, true));
  ASSERT_NO_THROW(b->activate());
  for (const int n : {1, 2, 3}) {
    EXPECT_EQ(read(n, 0x1000) & 0xFFFF, 0x0192u);
    EXPECT_EQ(read(n, 0x1600, 0), 2u);
    EXPECT_EQ(read(n, 0x1600, 1), 0x60400010u);
    EXPECT_EQ(read(n, 0x1600, 2), 0x607A0020u);
    EXPECT_EQ(read(n, 0x1A00, 0), 1u + 1u);  // 6041h, 6064h
    EXPECT_EQ(read(n, 0x1800, 1), 0x180u + static_cast<unsigned>(n));
    EXPECT_EQ(read(n, 0x1016, 1), (0x7Fu << 16) | 1000u);
    EXPECT_EQ(read(n, 0x1017), 20u);
    EXPECT_EQ(read(n, 0x6007), 3u);
    EXPECT_EQ(read(n, 0x6060) & 0xFF, 8u);
  }
  b->deactivate();
  const auto d = dump();
  const DumpFrame* reset = nullptr;
  for (const auto& f : d) {
    if (!f.error && f.id == 0 && f.data.size() == 2 && f.data[0] == 0x82) reset = &f;
  }
  ASSERT_NE(reset, nullptr);
  for (const int n : {1, 2, 3}) {
    const DumpFrame* boot = find_frame(d, 0x700u + static_cast<unsigned>(n), reset->t_s);
    ASSERT_NE(boot, nullptr) << n;
    EXPECT_EQ(boot->data, std::vector<std::uint8_t>{0x00}) << "boot-up message of node " << n;
  }
}

TEST_F(Hil, EnableAll) {
  sim({1, 2, 3});
  auto b = bus(bus_params({1, 2, 3}, OperatingMode::kCyclicSyncPosition, true));
  TestMaster m(*b, MasterPlan{});
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  m.run(100);
  const long c = m.first_cycle([](const CycleRecord& r) { return enabled(r.sw[0]) && enabled(r.sw[1]) && enabled(r.sw[2]); });
  ASSERT_GE(c, 0);
  // Shutdown, switch on, enable operation: three exchanges, each one cycle out and back.
  EXPECT_LE(c, 10) << "cycles to Operation Enabled";
  long dropped_out = -1;
  for (std::size_t k = static_cast<std::size_t>(c); k < m.cycles_run() && dropped_out < 0; ++k) {
    for (int i = 0; i < 3; ++i) {
      if (!enabled(m.records()[k].sw[i])) dropped_out = static_cast<long>(k);
    }
  }
  EXPECT_EQ(dropped_out, -1) << "an axis left Operation Enabled";
  EXPECT_EQ(m.events.first(rt::EventCode::kDriveFault), nullptr);
}

// The drive samples its position at SYNC k before it starts on the target of that SYNC, so
// q(k+1) trails ref(k) by one target step |ref(k) − ref(k−1)| (which grows when the VM delays a
// cycle). The largest error beyond that step after the enable transient is the drive's own loop
// error. The VM is not a real-time system: when the host stalls it for whole periods, the loop
// skips them (the reference is sampled at t_k) and the drive needs a few cycles to catch up with
// the larger step. Cycles within kSettle of a skipped period are therefore not judged; they are
// counted, and the caller bounds how many there may be.
struct Tracking {
  double worst = 0.0;
  std::size_t judged = 0, after_stall = 0;
};
Tracking max_tracking_error(const TestMaster& m, std::size_t axes, long from) {
  constexpr long kSettle = 20;
  Tracking t;
  long last_skip = -kSettle - 1;
  for (std::size_t k = static_cast<std::size_t>(from); k + 1 < m.cycles_run(); ++k) {
    const auto& r = m.records();
    if (r[k + 1].t_k - r[k].t_k > rt::kNanosPerMilli || r[k].t_k - r[k - 1].t_k > rt::kNanosPerMilli) {
      last_skip = static_cast<long>(k);
    }
    if (static_cast<long>(k) - last_skip <= kSettle) {
      ++t.after_stall;
      continue;
    }
    ++t.judged;
    for (std::size_t i = 0; i < axes; ++i) {
      if (!r[k + 1].fresh[i]) continue;
      const double step = std::abs(r[k].ref[i] - r[k - 1].ref[i]);
      t.worst = std::max(t.worst, std::abs(r[k + 1].q[i] - r[k].ref[i]) - step);
    }
  }
  return t;
}

// Two axes tracking a 1 rad swing: the error beyond one target step after `settle` cycles of
// enable transient stays below `bound`, enough cycles are judged, and axis `moving` really moved.
void check_tracking(const TestMaster& m, const char* what, long settle, double bound, std::size_t moving) {
  const long on = m.first_cycle([](const CycleRecord& r) { return enabled(r.sw[0]) && enabled(r.sw[1]); });
  ASSERT_GE(on, 0);
  const Tracking t = max_tracking_error(m, 2, on + settle);
  std::printf("[ figure ] %s beyond one target step %.5f rad (%zu cycles judged, %zu after a VM stall)\n", what,
              t.worst, t.judged, t.after_stall);
  EXPECT_LT(t.worst, bound);
  EXPECT_GT(t.judged, 3 * t.after_stall) << "the VM stalled too often to judge the tracking";
  double excursion = 0.0;
  const auto start = static_cast<std::size_t>(on);
  for (std::size_t k = start; k < m.cycles_run(); ++k) {
    excursion = std::max(excursion, std::abs(m.records()[k].q[moving] - m.records()[start].q[moving]));
  }
  EXPECT_GT(excursion, 0.5) << "the axis must really move (the reference swings 1 rad)";
}

TEST_F(Hil, CspTrackingAt1kHz) {
  sim({1, 2});
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncPosition));
  MasterPlan plan;
  plan.amplitude_rad = 0.5;
  plan.frequency_hz = 1.0;  // peak 3.1 rad/s, 19.7 rad/s²
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  m.run(600);
  check_tracking(m, "CSP max following error", 5, 0.01, 0);
}

TEST_F(Hil, CstComputedTorqueTracking) {
  sim({1, 2});
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncTorque));
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncTorque;
  plan.amplitude_rad = 0.5;
  plan.frequency_hz = 0.5;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  m.run(600);
  check_tracking(m, "CST computed-torque max tracking error", 50, 0.05, 1);
}

TEST_F(Hil, QuickStopAndDisable) {
  sim({1, 2});
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity));
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncVelocity;
  plan.velocity_rad_s = 2.0;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  run_with(m, 240, 250, [&] { m.goal = Goal::kQuickStop; });
  const long qs = m.first_cycle([](const CycleRecord& r) { return r.cw[0] == 0x0002; });
  ASSERT_GE(qs, 0);
  const auto& r = m.records();
  EXPECT_GT(std::abs(r[static_cast<std::size_t>(qs)].v[0]), 1.5) << "moving before the stop";
  // Ramp at 6085h = 20 rev/s² (125.7 rad/s²) from 2 rad/s: 16 ms, then Switch On Disabled.
  const long stopped = m.first_cycle([&](const CycleRecord& x) {
    return &x >= &r[static_cast<std::size_t>(qs)] && drivers::cia402::decode_state(x.sw[0]) == DriveState::kSwitchOnDisabled &&
           drivers::cia402::decode_state(x.sw[1]) == DriveState::kSwitchOnDisabled;
  });
  ASSERT_GE(stopped, 0);
  EXPECT_LE(stopped - qs, 40) << "cycles from quick stop to Switch On Disabled";
  bool saw_qsa = false;
  for (long k = qs; k < stopped; ++k) saw_qsa = saw_qsa || drivers::cia402::decode_state(r[static_cast<std::size_t>(k)].sw[0]) == DriveState::kQuickStopActive;
  EXPECT_TRUE(saw_qsa);
  for (std::size_t k = static_cast<std::size_t>(stopped) + 2; k < m.cycles_run(); ++k) {
    EXPECT_EQ(r[k].v[0], 0.0);
    EXPECT_EQ(drivers::cia402::decode_state(r[k].sw[0]), DriveState::kSwitchOnDisabled);
  }
}

// Rows 1 and 2: fault on node 2 (axis 1) while both axes move.
void check_drive_fault(TestMaster& m, const std::vector<DumpFrame>& d, bool with_emcy) {
  const auto* f = m.events.first(rt::EventCode::kDriveFault, 1);
  ASSERT_NE(f, nullptr);
  const long arrived = m.first_cycle([](const CycleRecord& r) { return (r.sw[1] & 0x4F) == 0x08 || (r.sw[1] & 0x4F) == 0x0F; });
  EXPECT_EQ(static_cast<long>(f->cycle), arrived) << "axis FAULT in the cycle it arrives";
  // An EMCY 8130h means a drive lost the master's heartbeat: the VM stalled the master longer
  // than the consumer time, and the scenario's premise is gone.
  for (std::size_t i = 0; i < m.events.size(); ++i) {
    ASSERT_FALSE(m.events.at(i).code == rt::EventCode::kEmergency && m.events.at(i).value == 0x8130 &&
                 m.events.at(i).cycle <= f->cycle + 1)
        << "a drive lost the master's heartbeat at cycle " << m.events.at(i).cycle << " (VM overloaded)";
  }
  const auto* e = m.events.first(rt::EventCode::kEmergency, 1);
  // The fault arrives with the EMCY or with the statusword, whichever comes first.
  const long fault_cycle = e != nullptr ? std::min(static_cast<long>(e->cycle), static_cast<long>(f->cycle))
                                        : static_cast<long>(f->cycle);
  const long stop = m.first_cycle([](const CycleRecord& r) { return r.cw[0] == 0x0002; });
  ASSERT_GE(stop, 0);
  EXPECT_LE(stop - fault_cycle, 1) << "group stop commanded ≤ 1 cycle later";
  EXPECT_GE(stop - fault_cycle, 0);
  const DumpFrame* emcy = find_frame(d, 0x82, 0.0);
  if (with_emcy) {
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->raw_len, 8u);
    EXPECT_EQ(e->raw[0] | (e->raw[1] << 8), drivers::canopen::emcy_code::kMotorOverTemperature);
    ASSERT_NE(emcy, nullptr);
    EXPECT_EQ(e->raw[0], emcy->data[0]);
    const DumpFrame* qs = find_frame(d, 0x201, emcy->t_s, 0x0002);
    ASSERT_NE(qs, nullptr);
    // On the wire, in cycles: RPDOs to axis 0 between the EMCY and the first quick stop.
    int rpdos_between = 0;
    for (const auto& x : d) rpdos_between += (!x.error && x.id == 0x201 && x.t_s > emcy->t_s && x.t_s < qs->t_s) ? 1 : 0;
    std::printf("[ figure ] EMCY → quick-stop RPDO on the other axis: %.3f ms, %d cycles in between\n",
                (qs->t_s - emcy->t_s) * 1e3, rpdos_between);
    EXPECT_LE(rpdos_between, 1);
  } else {
    EXPECT_EQ(e, nullptr);
    EXPECT_EQ(emcy, nullptr);
  }
  EXPECT_EQ(m.records()[m.cycles_run() - 1].cw[1] & 0x0F, 0u) << "never re-enabled";
}

TEST_F(Hil, Row1DriveFaultWithEmcy) {
  sim({1, 2});
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity));
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncVelocity;
  plan.velocity_rad_s = 1.0;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  run_with(m, 240, 250, [] { inject(2, 0x2000, 1, 1); });
  check_drive_fault(m, dump(), true);
}

TEST_F(Hil, Row2FaultBitWithoutEmcy) {
  sim({1, 2});
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity));
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncVelocity;
  plan.velocity_rad_s = 1.0;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  run_with(m, 240, 250, [] { inject(2, 0x2000, 2, 1); });
  check_drive_fault(m, dump(), false);
}

TEST_F(Hil, Row3HeartbeatLost) {
  sim({1, 2});
  auto p = bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity);
  auto b = bus(p);
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncVelocity;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  run_with(m, 190, 400, [] { inject(2, 0x2001, 1, 1); });
  const auto* e = m.events.first(rt::EventCode::kHeartbeatLost, 1);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->value, 0x8130);
  EXPECT_TRUE(b->diagnostics(1).lost);
  EXPECT_FALSE(b->diagnostics(0).lost);
  const long stop = m.first_cycle([](const CycleRecord& r) { return r.cw[0] == 0x0002; });
  EXPECT_LE(stop - static_cast<long>(e->cycle), 1);
  EXPECT_GE(stop - static_cast<long>(e->cycle), 0);
  const auto d = dump();
  // Consumer time from the last heartbeat on the wire to the group stop on the wire.
  double last_hb = 0.0;
  for (const auto& f : d) {
    if (!f.error && f.id == 0x702) last_hb = f.t_s;
  }
  const DumpFrame* qs = find_frame(d, 0x201, last_hb, 0x0002);
  ASSERT_NE(qs, nullptr);
  const double detect_ms = (qs->t_s - last_hb) * 1e3;
  const double consumer_ms = static_cast<double>(p.axes[1].heartbeat_consumer_ns) / 1e6;
  // "± 1 cycle" in real cycles: the longest SYNC interval around the detection.
  double cycle_ms = 1.0;
  double prev_sync = 0.0;
  for (const auto& f : d) {
    if (f.error || f.id != 0x080) continue;
    if (prev_sync > 0.0 && f.t_s > last_hb + consumer_ms * 1e-3 - 0.05 && f.t_s < qs->t_s + 0.05) {
      cycle_ms = std::max(cycle_ms, (f.t_s - prev_sync) * 1e3);
    }
    prev_sync = f.t_s;
  }
  std::printf("[ figure ] last heartbeat → group stop on the wire: %.3f ms (consumer %.0f ms, longest cycle %.2f ms)\n",
              detect_ms, consumer_ms, cycle_ms);
  EXPECT_GE(detect_ms, consumer_ms - cycle_ms);
  EXPECT_LE(detect_ms, consumer_ms + 2.0 * cycle_ms);
}

TEST_F(Hil, Row4NodeNeverBoots) {
  capture("0:0,#FFFFFFFF");  // every frame: the scenario asserts that none but boot traffic is sent
  sim({1});
  sim({3}, {"--silent"});
  auto p = bus_params({1, 3}, OperatingMode::kCyclicSyncPosition);
  auto b = bus(p);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    b->activate();
    FAIL() << "activate() must fail when a node never boots";
  } catch (const std::runtime_error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("node(s) 3 did not boot"), std::string::npos) << w;
    EXPECT_EQ(w.find("node(s) 1"), std::string::npos) << w;
  }
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Not before the deadline; after it only by the VM's slowness.
  EXPECT_GE(waited, rt::to_seconds(p.boot_timeout_ns) - 0.01);
  EXPECT_LT(waited, rt::to_seconds(p.boot_timeout_ns) + 2.0);
  const auto d = dump();
  for (const auto& f : d) {
    EXPECT_FALSE(!f.error && f.id >= 0x200 && f.id < 0x580) << "no PDO may be sent: " << std::hex << f.id;
    EXPECT_FALSE(!f.error && f.id == 0 && !f.data.empty() && f.data[0] == 0x01) << "no NMT start";
    EXPECT_FALSE(!f.error && f.id == 0x703) << "the silent node said something";
  }
}

TEST_F(Hil, Row5FeedbackStale) {
  sim({1, 2});
  auto p = bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity);
  auto b = bus(p);
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncVelocity;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  std::uint64_t injected_at = 0;
  run_with(m, 190, 300, [&] {
    injected_at = m.cycle_now.load();
    inject(1, 0x2002, 40, 2);  // 40 SYNCs without TPDOs
  });
  const auto* e = m.events.first(rt::EventCode::kFeedbackStale, 0);
  ASSERT_NE(e, nullptr);
  const long n = static_cast<long>(p.stale_after_cycles);
  const long at = static_cast<long>(e->cycle);
  EXPECT_GE(e->cycle, injected_at);
  ASSERT_GT(at, n);
  // Stale after the configured N cycles without fresh data: the N cycles up to the event had
  // none, the one before them had.
  EXPECT_TRUE(m.records()[static_cast<std::size_t>(at - n)].fresh[0]);
  for (long k = at - n + 1; k <= at; ++k) EXPECT_FALSE(m.records()[static_cast<std::size_t>(k)].fresh[0]) << k;
  const long stop = m.first_cycle([](const CycleRecord& r) { return r.cw[1] == 0x0002; });
  EXPECT_LE(stop - at, 1);
  EXPECT_GE(stop - at, 0);
  // Never fresh again once stale, although the TPDOs come back after 40 cycles: more arrived
  // than the two per SYNC up to the event could account for.
  for (std::size_t k = e->cycle; k < m.cycles_run(); ++k) EXPECT_FALSE(m.records()[k].fresh[0]) << k;
  EXPECT_GT(b->diagnostics(0).tpdos, 2 * (e->cycle + 1)) << "the TPDOs did come back";
}

TEST_F(Hil, Row6ShortLongAndGarbageFrames) {
  sim({1, 2});
  auto p = bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity);
  auto b = bus(p);
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncVelocity;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  std::uint64_t short_from = 0;
  m.run([&] {
    m.wait_enabled_for(140);
    inject(2, 0x2007, 200, 1);  // 200 random frames
    m.wait_cycles(250);
    short_from = m.cycle_now.load();
    inject(1, 0x2003, static_cast<std::uint8_t>(-1), 1);  // TPDOs one byte short
    inject(2, 0x2003, 1, 1);                              // TPDOs one byte long
    m.stop_after(300);
  });
  EXPECT_GE(m.cycles_run(), short_from + 300) << "the cycle survived";
  // Random frames that hit a node's identifiers with a wrong length count as that node's bad
  // frames (node 2's own burst may fault axis 1 already); node 1 is only hit by the short TPDOs.
  EXPECT_GE(b->unknown_frames(), 150u) << "random frames are dropped and counted";
  const auto* first0 = m.events.first(rt::EventCode::kFrameError, 0);
  const auto* first1 = m.events.first(rt::EventCode::kFrameError, 1);
  ASSERT_NE(first0, nullptr);
  ASSERT_NE(first1, nullptr);
  EXPECT_GE(first0->cycle, short_from);
  for (int axis : {0, 1}) {
    const auto* e = m.events.first(rt::EventCode::kFrameError, axis);
    ASSERT_NE(e, nullptr) << axis;
    EXPECT_TRUE(b->diagnostics(static_cast<std::size_t>(axis)).frame_fault);
    EXPECT_GE(b->diagnostics(static_cast<std::size_t>(axis)).bad_frames, p.frame_error_limit);
  }
  // first_cycle() is −1 when there was no group stop at all: that must fail, not pass the bound.
  const long stop = m.first_cycle([](const CycleRecord& r) { return r.group_stop; });
  const long fault = static_cast<long>(std::min(first0->cycle, first1->cycle));
  ASSERT_GE(stop, 0) << "the frame faults must stop the group";
  EXPECT_GE(stop - fault, 0);
  EXPECT_LE(stop - fault, 1);
  std::printf("[ figure ] unknown frames dropped %llu, bad frames %llu + %llu\n",
              static_cast<unsigned long long>(b->unknown_frames()),
              static_cast<unsigned long long>(b->diagnostics(0).bad_frames),
              static_cast<unsigned long long>(b->diagnostics(1).bad_frames));
}

TEST_F(Hil, Row7ErrorPassiveAndBusOff) {
  sim({1, 2});
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity));
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncVelocity;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  m.run([&] {
    m.wait_enabled_for(190);
    inject(2, 0x2006, 1, 1);  // error passive
    m.wait_cycles(200);
    inject(2, 0x2006, 2, 1);  // bus-off
    m.stop_after(300);
  });
  const auto* passive = m.events.first(rt::EventCode::kBusErrorPassive);
  ASSERT_NE(passive, nullptr);
  EXPECT_EQ(passive->severity, rt::Severity::kWarning);
  const auto* off = m.events.first(rt::EventCode::kBusOff);
  ASSERT_NE(off, nullptr);
  EXPECT_EQ(off->severity, rt::Severity::kFault);
  EXPECT_GT(off->cycle, passive->cycle);
  // Error passive alone degrades, it does not stop.
  EXPECT_EQ(m.records()[passive->cycle].status, BusStatus::kDegraded);
  EXPECT_FALSE(m.records()[passive->cycle].group_stop);
  const long stop = m.first_cycle([](const CycleRecord& r) { return r.group_stop; });
  EXPECT_EQ(stop, static_cast<long>(off->cycle));
  for (std::size_t k = off->cycle; k < m.cycles_run(); ++k) {
    EXPECT_EQ(m.records()[k].status, BusStatus::kFault) << "latched until a reset command";
    for (int i = 0; i < 2; ++i) EXPECT_NE(m.records()[k].cw[i], 0x000F) << "no re-enable after recovery";
  }
  EXPECT_TRUE(b->diagnostics(0).lost && b->diagnostics(1).lost);
}

TEST_F(Hil, DcSyncEstimateConverges) {
  sim({1}, {"--drift-ppm", "50", "--offset-us", "123456"});
  sim({2}, {"--drift-ppm", "-30"});
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncPosition));
  TestMaster m(*b, MasterPlan{});
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  m.run(800);
  const auto& a = b->diagnostics(0);
  const auto& c = b->diagnostics(1);
  std::printf("[ figure ] DC: node 1 drift %.2f ppm (50), sync error %.1f µs; node 2 drift %.2f ppm (-30), sync error %.1f µs\n",
              a.drift_ppm, a.sync_error_ns / 1e3, c.drift_ppm, c.sync_error_ns / 1e3);
  EXPECT_GE(a.sync_samples, 200u);
  EXPECT_NEAR(a.drift_ppm, 50.0, 5.0);
  EXPECT_NEAR(c.drift_ppm, -30.0, 5.0);
  EXPECT_LT(a.sync_error_ns, 20'000.0);
  EXPECT_LT(c.sync_error_ns, 20'000.0);
}

TEST_F(Hil, CansendByHandGetsTheDeviceType) {
  sim({5});
  Process cs({"cansend", "vcan0", "605#4000100000000000"});
  std::this_thread::sleep_for(200ms);
  const auto d = dump();
  const DumpFrame* r = find_frame(d, 0x585, 0.0);
  ASSERT_NE(r, nullptr);
  ASSERT_EQ(r->data.size(), 8u);
  EXPECT_EQ(r->data[0], 0x43);  // expedited upload response, 4 bytes
  EXPECT_EQ(r->data[1] | (r->data[2] << 8), 0x1000);
  EXPECT_EQ(r->data[4] | (r->data[5] << 8), 0x0192);
}

}  // namespace
}  // namespace motion::hil
