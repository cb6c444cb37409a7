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
#include "tests/hil/hil_support.hpp"

namespace motion::hil {
namespace {

using drivers::BusStatus;
using drivers::OperatingMode;
using drivers::canopen::CanOpenBus;
using drivers::canopen::SocketCanPort;
using drivers::cia402::DriveState;
using drivers::cia402::Goal;
using namespace std::chrono_literals;

constexpr double kCycleS = 1e-3;

// First frame with `id` (and cw, for RPDOs) at or after time t.
const DumpFrame* find_frame(const std::vector<DumpFrame>& d, std::uint32_t id, double after_s,
                             int cw = -1) {
  for (const auto& f : d) {
    if (f.error || f.id != id || f.t_s < after_s) continue;
    if (cw >= 0 && (f.data.size() < 2 || (f.data[0] | (f.data[1] << 8)) != cw)) continue;
    return &f;
  }
  return nullptr;
}


bool has_candump_file(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return false;
  bool found = false;
  while (dirent* e = ::readdir(d)) found = found || std::strncmp(e->d_name, "candump-", 8) == 0;
  ::closedir(d);
  return found;
}

class Hil : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = test_dir(std::string(info->test_suite_name()) + "." + info->name());
    // Priorities inside the VM, which has one CPU: the master's loop 90, the drives 80 (they
    // answer within the cycle), candump 70 (it stamps in the kernel, so it may read late but must
    // not starve), this thread 60 (fault injection must get through while the others run).
    sched_param sp{};
    sp.sched_priority = 60;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);  // best effort: root in the VM
    capture(kScenarioFrames);
  }
  // The frames the scenarios read back: NMT, SYNC and EMCY, axis 0's RPDO, SDO, heartbeats and
  // error frames. The kernel filters the rest (TPDOs, the other RPDOs) out of candump's socket:
  // inside user-mode Linux each system call costs tens of µs, and candump spends two per frame.
  static constexpr const char* kScenarioFrames = "000:7FF,080:780,201:7FF,580:780,600:780,700:780,#FFFFFFFF";
  // (Re)starts candump with `filters`; returns once its socket is bound.
  void capture(const std::string& filters) {
    if (candump_) candump_->kill(SIGTERM);
    candump_.reset();
    remove_candump_logs(dir_);
    candump_ = std::make_unique<Process>(std::vector<std::string>{
        "sh", "-c", "cd " + dir_ + " && exec chrt -f 70 candump -l vcan0," + filters});
    // candump creates its log file once its socket is bound: from then on nothing is missed.
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (!has_candump_file(dir_) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
    ASSERT_TRUE(has_candump_file(dir_)) << "candump did not start";
    std::this_thread::sleep_for(20ms);
  }
  void TearDown() override {
    sims_.clear();
    std::this_thread::sleep_for(50ms);
    if (candump_) candump_->kill(SIGTERM);
  }
  void sim(const std::vector<int>& nodes, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {"chrt", "-f", "80", bin_dir() + "/motion-drive-sim", "--interface", "vcan0"};
    for (const int n : nodes) {
      argv.push_back("--node-id");
      argv.push_back(std::to_string(n));
    }
    argv.insert(argv.end(), extra.begin(), extra.end());
    const bool silent = std::find(extra.begin(), extra.end(), "--silent") != extra.end();
    SocketCanPort watch("vcan0");
    sims_.push_back(std::make_unique<Process>(argv, dir_ + "/sim.log"));
    if (silent) {
      std::this_thread::sleep_for(300ms);
      return;
    }
    // Ready when every node's boot-up message is on the bus (process start is slow in the VM).
    std::set<int> missing(nodes.begin(), nodes.end());
    const rt::Nanos deadline = rt::monotonic_now() + 5 * rt::kNanosPerSecond;
    drivers::canopen::CanFrame f;
    while (!missing.empty() && rt::monotonic_now() < deadline) {
      watch.wait_readable(10 * rt::kNanosPerMilli);
      while (watch.receive(f)) {
        if (f.id > 0x700 && f.id <= 0x77F && f.len == 1 && f.data[0] == 0) missing.erase(static_cast<int>(f.id - 0x700));
      }
    }
    ASSERT_TRUE(missing.empty()) << "motion-drive-sim did not boot within 5 s";
  }
  static std::unique_ptr<CanOpenBus> bus(const drivers::canopen::CanOpenBusParams& p) {
    return std::make_unique<CanOpenBus>(p, std::make_unique<SocketCanPort>("vcan0", SocketCanPort::Options{true, true}));
  }
  void ready() {}
  // An SDO write from a second client on the bus: the fault injection.
  static void inject(int node, std::uint16_t index, std::uint32_t value, int bytes) {
    SocketCanPort side("vcan0");
    drivers::canopen::SdoChannel sdo(side, rt::kNanosPerSecond);  // a loaded VM answers late
    sdo.write(static_cast<std::uint8_t>(node), index, 0, value, bytes);
  }
  static std::uint32_t read(int node, std::uint16_t index, std::uint8_t sub = 0) {
    SocketCanPort side("vcan0");
    drivers::canopen::SdoChannel sdo(side, rt::kNanosPerSecond);  // a loaded VM answers late
    return sdo.read_u32(static_cast<std::uint8_t>(node), index, sub);
  }
  // Runs the master; once every axis has been enabled for `settle` cycles calls `at`, then runs
  // `tail` more cycles.
  static void run_with(TestMaster& m, std::uint64_t settle, std::uint64_t tail, const std::function<void()>& at) {
    m.run([&] {
      m.wait_enabled_for(settle);
      at();
      m.stop_after(tail);
    });
  }
  std::vector<DumpFrame> dump() {
    candump_->kill(SIGTERM);
    candump_.reset();
    return read_candump(dir_);
  }
  std::string dir_;
  std::unique_ptr<Process> candump_;
  std::vector<std::unique_ptr<Process>> sims_;
};

bool enabled(std::uint16_t sw) { return drivers::cia402::decode_state(sw) == DriveState::kOperationEnabled; }

TEST_F(Hil, BootOfThreeNodes) {
  sim({1, 2, 3});  // one process serving three node ids
  ready();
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
  ready();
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

TEST_F(Hil, CspTrackingAt1kHz) {
  sim({1, 2});
  ready();
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncPosition));
  MasterPlan plan;
  plan.amplitude_rad = 0.5;
  plan.frequency_hz = 1.0;  // peak 3.1 rad/s, 19.7 rad/s²
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  m.run(600);
  const long on = m.first_cycle([](const CycleRecord& r) { return enabled(r.sw[0]) && enabled(r.sw[1]); });
  ASSERT_GE(on, 0);
  const Tracking t = max_tracking_error(m, 2, on + 5);
  std::printf("[ figure ] CSP max following error beyond one target step %.5f rad (%zu cycles judged, %zu after a VM stall)\n",
              t.worst, t.judged, t.after_stall);
  EXPECT_LT(t.worst, 0.01);
  EXPECT_GT(t.judged, 3 * t.after_stall) << "the VM stalled too often to judge the tracking";
  double excursion = 0.0;
  for (std::size_t k = static_cast<std::size_t>(on); k < m.cycles_run(); ++k) {
    excursion = std::max(excursion, std::abs(m.records()[k].q[0] - m.records()[static_cast<std::size_t>(on)].q[0]));
  }
  EXPECT_GT(excursion, 0.5) << "the axis must really move (the reference swings 1 rad)";
}

TEST_F(Hil, CstComputedTorqueTracking) {
  sim({1, 2});
  ready();
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncTorque));
  MasterPlan plan;
  plan.mode = OperatingMode::kCyclicSyncTorque;
  plan.amplitude_rad = 0.5;
  plan.frequency_hz = 0.5;
  TestMaster m(*b, plan);
  b->activate();  // after the master's memory is set up: its heartbeat starts at once
  m.run(600);
  const long on = m.first_cycle([](const CycleRecord& r) { return enabled(r.sw[0]) && enabled(r.sw[1]); });
  ASSERT_GE(on, 0);
  const Tracking t = max_tracking_error(m, 2, on + 50);
  std::printf("[ figure ] CST computed-torque max tracking error beyond one target step %.5f rad (%zu cycles judged, %zu after a VM stall)\n",
              t.worst, t.judged, t.after_stall);
  EXPECT_LT(t.worst, 0.05);
  EXPECT_GT(t.judged, 3 * t.after_stall) << "the VM stalled too often to judge the tracking";
  double excursion = 0.0;
  for (std::size_t k = static_cast<std::size_t>(on); k < m.cycles_run(); ++k) {
    excursion = std::max(excursion, std::abs(m.records()[k].q[1] - m.records()[static_cast<std::size_t>(on)].q[1]));
  }
  EXPECT_GT(excursion, 0.5) << "the axis must really move (the reference swings 1 rad)";
}

TEST_F(Hil, QuickStopAndDisable) {
  sim({1, 2});
  ready();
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
  ready();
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
  ready();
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
  ready();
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
  ready();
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
  ready();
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
  ready();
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
  const long stop = m.first_cycle([](const CycleRecord& r) { return r.group_stop; });
  EXPECT_LE(stop - static_cast<long>(std::min(first0->cycle, first1->cycle)), 1);
  std::printf("[ figure ] unknown frames dropped %llu, bad frames %llu + %llu\n",
              static_cast<unsigned long long>(b->unknown_frames()),
              static_cast<unsigned long long>(b->diagnostics(0).bad_frames),
              static_cast<unsigned long long>(b->diagnostics(1).bad_frames));
}

TEST_F(Hil, Row7ErrorPassiveAndBusOff) {
  sim({1, 2});
  ready();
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

TEST_F(Hil, Row8MasterKilledDrivesStopOnTheirOwn) {
  sim({1, 2});
  ready();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity));
      MasterPlan plan;
      plan.mode = OperatingMode::kCyclicSyncVelocity;
      plan.velocity_rad_s = 3.0;
      TestMaster m(*b, plan);
      b->activate();  // after the master's memory is set up: its heartbeat starts at once
      m.run(15000);
    } catch (...) {
    }
    ::_exit(0);
  }
  // The child master boots, configures and enables the drives; wait until they move.
  std::int32_t v_before = 0;
  for (int i = 0; i < 100 && std::abs(v_before) < 131072 / 4; ++i) {
    std::this_thread::sleep_for(100ms);
    try {
      v_before = static_cast<std::int32_t>(read(1, 0x606C));
    } catch (const std::exception&) {
    }
  }
  EXPECT_GT(std::abs(v_before), 131072 / 4) << "moving at 3 rad/s before the kill";
  const auto kill_time = std::chrono::system_clock::now();
  ::kill(child, SIGKILL);
  int st = 0;
  ::waitpid(child, &st, 0);
  // 1016h consumer 1000 ms, then 6007h = quick stop: ramp from 3 rad/s at 125 rad/s², then disabled.
  std::this_thread::sleep_for(1600ms);
  for (const int n : {1, 2}) {
    EXPECT_EQ(read(n, 0x6041) & 0x4F, 0x40u) << "node " << n << " Switch On Disabled by itself";
    EXPECT_EQ(read(n, 0x606C), 0u) << "node " << n << " stopped";
  }
  const double t_kill = std::chrono::duration<double>(kill_time.time_since_epoch()).count();
  // A restarted master comes up disabled: the drives stay in Switch On Disabled.
  auto b = bus(bus_params({1, 2}, OperatingMode::kCyclicSyncVelocity));
  b->activate();
  for (const int n : {1, 2}) EXPECT_EQ(read(n, 0x6041) & 0x4F, 0x40u);
  b->deactivate();
  const auto d = dump();
  for (const unsigned n : {1u, 2u}) {
    const DumpFrame* e = find_frame(d, 0x80 + n, t_kill);
    ASSERT_NE(e, nullptr) << "EMCY 8130h of node " << n;
    EXPECT_EQ(e->data[0] | (e->data[1] << 8), 0x8130);
    // From the master's last heartbeat on the wire: the drive's consumer time (1016h), plus
    // however late the VM let the drive's 1 ms tick run.
    double last_hb = 0.0;
    for (const auto& x : d) {
      if (!x.error && x.id == 0x77F && x.t_s < e->t_s) last_hb = x.t_s;
    }
    std::printf("[ figure ] node %u: SIGKILL → EMCY 8130h %.1f ms, last master heartbeat → EMCY %.1f ms\n", n,
                (e->t_s - t_kill) * 1e3, (e->t_s - last_hb) * 1e3);
    EXPECT_GE(e->t_s - last_hb, 1.0) << "not before the consumer time";
    EXPECT_LT(e->t_s - last_hb, 1.6);
  }
}

TEST_F(Hil, DcSyncEstimateConverges) {
  sim({1}, {"--drift-ppm", "50", "--offset-us", "123456"});
  sim({2}, {"--drift-ppm", "-30"});
  ready();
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
  ready();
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
