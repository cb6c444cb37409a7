// The EtherCAT master and motion-ecat-sim in two network namespaces joined by a veth pair that
// the test makes and removes: scan, ESM, SDO and PDO at 1 kHz and 4 kHz, DC with slaves drifting
// ±100 ppm (checked against the simulator's own SYNC0 instants), every fault injection with its
// bound in cycles, and tshark's EtherCAT dissector over a capture of it all. Every frame stays on
// the pair: the master's socket is bound to its end, the simulator's to the other.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "drivers/cia402/drive_model.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/ethercat/al_state.hpp"
#include "drivers/ethercat/registers.hpp"
#include "drivers/ethercat/transport.hpp"
#include "tests/netns/netns_master.hpp"
#include "tests/netns/veth_pair.hpp"
#include "tests/netns/tshark_count.hpp"
#include "tests/support/subprocess.hpp"

namespace motion::netns {
namespace {

using drivers::ethercat::EthercatBus;
using drivers::ethercat::EthercatBusParams;

class EcatNetns : public ::testing::Test {
 public:
  void start_sim(std::size_t slaves, std::vector<std::string> extra = {}) {
    slaves_ = slaves;
    std::vector<std::string> args = {"netns", "exec", pair.segment_ns(), bin_dir() + "/motion-ecat-sim",
                                     "--interface", pair.segment_if(), "--slaves", std::to_string(slaves)};
    args.insert(args.end(), extra.begin(), extra.end());
    sim_log_ = ::testing::TempDir() + "ecat_sim_" + pair.segment_ns() + ".log";
    sim_ = std::make_unique<test::BackgroundProcess>("/usr/sbin/ip", args, sim_log_);
  }
  /// A bus on the master's end; waits until the simulated segment answers a broadcast read.
  std::unique_ptr<EthercatBus> make_bus(rt::Nanos period, drivers::OperatingMode mode = drivers::OperatingMode::kCyclicSyncPosition) {
    params.name = "ecat-netns";
    params.interface = pair.master_if();
    params.period_ns = period;
    params.axes.clear();
    for (std::size_t i = 0; i < slaves_; ++i) {
      drivers::ethercat::EthercatAxisParams a;
      a.name = "axis" + std::to_string(i);
      a.position = static_cast<std::uint16_t>(i);
      a.vendor_id = 0x00000C0D;
      a.product_code = 0x00000402;
      a.mode = mode;
      params.axes.push_back(a);
    }
    auto port = pair.open_master_port();
    rt::MonotonicClock mono;
    drivers::ethercat::Transport probe(*port, mono, 50 * rt::kNanosPerMilli, 0);
    std::uint8_t b = 0;
    for (int tries = 0; tries < 100; ++tries) {
      try {
        if (probe.brd(drivers::ethercat::reg::kType, &b, 1) == slaves_) break;
      } catch (const drivers::ethercat::TransportError&) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return std::make_unique<EthercatBus>(params, std::move(port), &clock);
  }
  /// Stops the simulator (SIGTERM: it writes its SYNC0 log) and returns its output.
  std::string stop_sim() {
    if (!sim_) return {};
    sim_->terminate();
    sim_.reset();
    std::ifstream in(sim_log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void TearDown() override { stop_sim(); }

  VethPair pair;
  EthercatBusParams params;
  rt::SteeredClock clock;
  std::size_t slaves_ = 0;
  std::unique_ptr<test::BackgroundProcess> sim_;
  std::string sim_log_;
};

bool enabled(std::uint16_t sw) {
  return drivers::cia402::decode_state(sw) == drivers::cia402::DriveState::kOperationEnabled;
}

void print_summary(const NetnsMaster& m, const rt::StatsSummary& s, const EthercatBus& bus) {
  const auto& d = bus.diagnostics();
  std::printf("[ diag ] cycles %zu, sent %llu, lost %llu (max %u in a row), foreign %llu, wkc errors %llu; wake p99 %.1f us max %.1f us\n",
              m.cycles_run(), static_cast<unsigned long long>(d.frames_sent), static_cast<unsigned long long>(d.frames_lost),
              d.max_lost_in_row, static_cast<unsigned long long>(d.foreign_frames), static_cast<unsigned long long>(d.wkc_errors),
              static_cast<double>(s.wake_p99) / 1e3, static_cast<double>(s.wake_max) / 1e3);
}

/// One run of the process-data exchange at `period`. Every check but the tracking bound holds on
/// every run. `retry` is set when the tracking bound failed on a loaded run (more than a tenth of
/// the cycles near a lost frame or a skipped cycle: a stalled simulator's drive can lag in windows
/// whose frames all came back); on a quiet run the bound is asserted.
void pdo_exchange(EcatNetns& t, rt::Nanos period, std::uint64_t cycles, bool& retry) {
  auto bus = t.make_bus(period);
  ASSERT_NO_THROW(bus->activate());
  EXPECT_EQ(bus->sdo_read(0, 0x1000, 0) & 0xFFFF, 0x0192u);
  EXPECT_EQ(bus->sdo_read(1, 0x1C12, 1), 0x1600u);
  NetnsMaster m(*bus, t.clock);
  const rt::StatsSummary s = m.run(cycles);
  print_summary(m, s, *bus);
  const long op = m.first([](const CycleRecord& r) { return r.phase == drivers::ethercat::StartupPhase::kOperational; });
  ASSERT_GE(op, 0) << "never in OP: " << m.events.describe();
  // OP follows dc_lock_cycles in a row in SAFE-OP with the phase error under its threshold and the
  // frame back; a cycle that breaks the run (a late wake pulls the error out, a frame is lost)
  // starts the count again. So: from the SYNC0 lead or the last break, whichever is later, the
  // lock's cycles plus the ESM round trips.
  const auto& rec = m.records();
  long run_start = static_cast<long>(t.params.sync0_lead_ns / period);
  int restarts = 0;
  for (long k = 0; k < op; ++k) {
    const CycleRecord& r = rec[static_cast<std::size_t>(k)];
    const bool holds = std::abs(r.phase_error_ns) < static_cast<double>(t.params.dc_lock_threshold_ns) && r.fresh;
    if (r.phase == drivers::ethercat::StartupPhase::kSafeOp && !holds && k + 1 > run_start) {
      run_start = k + 1;
      ++restarts;
    }
  }
  if (restarts > 0) std::printf("[ load ] the DC lock's run of %u cycles restarted %d times before OP\n", t.params.dc_lock_cycles, restarts);
  EXPECT_LE(op, run_start + static_cast<long>(t.params.dc_lock_cycles) + 10);
  const long on = m.first([](const CycleRecord& r) { return enabled(r.sw[0]) && enabled(r.sw[1]); });
  ASSERT_GE(on, op);
  EXPECT_LE(on - op, 10) << "shutdown, switch on, enable operation: three exchanges";
  if (s.wake_max >= t.params.watchdog_ns) {
    // The loop itself was held off longer than the slaves' process-data watchdog: they rightly
    // leave OP (AL code 0x001B), and nothing else may have happened.
    std::printf("[ load ] the RT loop woke %.1f ms late, beyond the %lld ms watchdog\n", static_cast<double>(s.wake_max) / 1e6,
                static_cast<long long>(t.params.watchdog_ns / rt::kNanosPerMilli));
    for (std::size_t i = 0; i < m.events.size(); ++i) {
      EXPECT_TRUE(m.events.at(i).code == rt::EventCode::kSlaveStateChange &&
                  static_cast<std::uint16_t>(m.events.at(i).limit) == drivers::ethercat::al_code::kSyncManagerWatchdog)
          << m.events.describe();
    }
  } else {
    EXPECT_EQ(m.events.size(), 0u) << m.events.describe();
  }
  // CSP: the drive reports q at the SYNC0 two cycles after the target was sent (one to reach it,
  // one to sample); A·ω·3T bounds the lag, the drive's own loop adds little at 1 Hz.
  // Only windows where every frame came back on time and no cycle was skipped: a lost frame's target never
  // reaches the drive, and that is the fault rows' business, not the tracking's.
  // After a missed target the drive's own position loop needs its settling time to catch up
  // (simulated drive: Kp 360 N m/rad, Kd 3.8 N m s/rad on 0.01 kg m², so ωn = 190 rad/s, ζ = 1,
  // settled to 2 % in 4/(ζωn) = 21 ms): cycles that close after one are left out too.
  const drivers::cia402::DrivePlantParams drive;
  const double wn = std::sqrt(drive.position_kp / drive.inertia_kgm2);
  const double zeta = drive.position_kd / (2.0 * std::sqrt(drive.position_kp * drive.inertia_kgm2));
  const auto settle = static_cast<std::size_t>(std::ceil(4.0 / (zeta * wn) / rt::to_seconds(period)));
  double worst = 0.0;
  std::size_t used = 0, skipped = 0, last_miss = 0;
  const double lag = 0.3 * 2.0 * M_PI * 1.0 * 3.0 * rt::to_seconds(period);
  for (std::size_t k = static_cast<std::size_t>(on) + 200; k + 4 < m.cycles_run(); ++k) {
    bool clean = true;
    // A cycle that woke more than T/2 late sends its frame after the next SYNC0: its target acts
    // a cycle later than the bound assumes.
    for (std::size_t j = k - 2; j <= k + 3; ++j) {
      const bool ok = rec[j].fresh && rec[j + 1].t_k - rec[j].t_k == period && rec[j].wake_late < period / 2;
      if (!ok) last_miss = std::max(last_miss, j);
      clean = clean && ok;
    }
    if (!clean || (last_miss != 0 && k < last_miss + settle)) {
      ++skipped;
      continue;
    }
    ++used;
    for (int i = 0; i < 2; ++i) worst = std::max(worst, std::abs(rec[k + 2].q[i] - rec[k].ref[i]));
  }
  std::printf("[ diag ] CSP worst |q(k+2) - ref(k)| %.5f rad (lag bound %.5f + drive loop) over %zu cycles; %zu near a lost frame or a skipped cycle (or within the drive's %zu-cycle settling after one) left out\n",
              worst, lag, used, skipped, settle);
  const bool loaded = skipped > m.cycles_run() / 10;
  if (loaded) std::printf("[ load ] %zu of %zu cycles near lost frames: the machine was loaded\n", skipped, m.cycles_run());
  retry = loaded && (used <= 200u || worst >= lag + 0.01);
  if (retry) return;
  EXPECT_GT(used, 200u) << "too few cycles with every frame back to judge tracking";
  EXPECT_LT(worst, lag + 0.01);
}

/// Up to three runs, each on a fresh simulator, while a loaded run misses the tracking bound;
/// each repeat is said, and three such runs fail the test.
void pdo_exchange_judged(EcatNetns& t, rt::Nanos period, std::uint64_t cycles) {
  for (int run = 1; run <= 3; ++run) {
    t.stop_sim();
    t.start_sim(2);
    bool retry = false;
    pdo_exchange(t, period, cycles, retry);
    if (::testing::Test::HasFatalFailure() || !retry) {
      if (run > 1) std::printf("[ load ] judged on run %d of 3 (the first try was loaded and missed the bound)\n", run);
      return;
    }
    std::printf("[ load ] run %d of 3 loaded and off the tracking bound: repeated\n", run);
  }
  ADD_FAILURE() << "three loaded runs in a row missed the tracking bound";
}

// The exchange tests measure and do not stop on lost frames: a shared machine without PREEMPT_RT
// can stall the simulator for milliseconds, and what a lost frame does is the fault tests' subject
// (with the default limit). Here tracking is judged where every frame came back.
constexpr std::uint32_t kNeverStop = 1000000;
TEST_F(EcatNetns, ScanEsmSdoAndPdoAt1kHz) {
  params.lost_frame_limit = kNeverStop;
  pdo_exchange_judged(*this, rt::kNanosPerMilli, 3000);
}

TEST_F(EcatNetns, PdoAt4kHz) {
  params.lost_frame_limit = kNeverStop;
  params.dc_lock_cycles = 200;
  pdo_exchange_judged(*this, 250 * rt::kNanosPerMicro, 8000);
}

struct PhaseStats {
  double mean = 0, p99 = 0, max = 0;
  std::size_t n = 0;
};
PhaseStats stats_of(std::vector<double> v) {
  PhaseStats s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  for (double& x : v) x = std::abs(x);
  std::sort(v.begin(), v.end());
  s.p99 = v[static_cast<std::size_t>(0.99 * static_cast<double>(v.size() - 1))];
  s.max = v.back();
  return s;
}

TEST_F(EcatNetns, DcConvergesWithSlavesDrifting100ppm) {
  const std::string log = ::testing::TempDir() + "ecat_sync0_" + pair.segment_ns() + ".txt";
  start_sim(3, {"--drift-ppm", "100,-100,50", "--sync-log", log});
  const rt::Nanos T = rt::kNanosPerMilli;
  auto bus = make_bus(T);
  ASSERT_NO_THROW(bus->activate());
  std::printf("[ diag ] reference clock rate from the static drift compensation: %.2f ppm\n", bus->diagnostics().initial_rate_ppm);
  for (std::size_t i = 0; i < 3; ++i) {
    std::printf("[ diag ] slave %zu: delay %lld ns, 0x092C %lld ns\n", i, static_cast<long long>(bus->slave(i).dc_delay_ns),
                static_cast<long long>(bus->slave(i).dc_difference_ns));
    EXPECT_LT(std::abs(bus->slave(i).dc_difference_ns), 1000) << "slave " << i << " settled during the static compensation";
  }
  NetnsMaster m(*bus, clock);
  const rt::StatsSummary s = m.run(5000);
  print_summary(m, s, *bus);
  EXPECT_NEAR(bus->diagnostics().rate_ppm, 100.0, 5.0) << "the lock's frequency: the reference clock's rate";
  const rt::Nanos start = bus->diagnostics().sync0_start_ns;
  stop_sim();
  std::map<std::size_t, std::vector<rt::Nanos>> sync0;
  std::ifstream in(log);
  std::size_t slave = 0, idx = 0;
  long long mono = 0;
  while (in >> slave >> idx >> mono) sync0[slave].push_back(mono);
  ASSERT_EQ(sync0.size(), 3u) << "SYNC0 log " << log;
  // Slave to slave: the n-th SYNC0 at the same host instant (the drift loops hold ±200 ppm apart).
  std::vector<double> spread;
  const std::size_t n0 = std::min({sync0[0].size(), sync0[1].size(), sync0[2].size()});
  for (std::size_t n = n0 / 2; n < n0; ++n) {
    const auto [lo, hi] = std::minmax({sync0[0][n], sync0[1][n], sync0[2][n]});
    spread.push_back(static_cast<double>(hi - lo));
  }
  const PhaseStats sp = stats_of(spread);
  std::printf("[ figure ] SYNC0 spread between slaves: mean %.0f ns, p99 %.0f ns, max %.0f ns over %zu SYNC0s\n", sp.mean, sp.p99,
              sp.max, sp.n);
  EXPECT_LT(sp.max, 1000.0) << "ETG: DC synchronisation well below 1 us";
  // Master to slaves: our t_k against the reference's SYNC0 for the same system time, from the
  // second half of the run (the lock has long settled; ωn = 2π·2 Hz settles in ~0.5 s).
  std::vector<double> truth, measured;
  for (std::size_t k = m.cycles_run() / 2; k < m.cycles_run(); ++k) {
    const CycleRecord& r = m.records()[k];
    if (r.t_k + params.sync0_shift_ns < start) continue;
    const auto n = static_cast<std::size_t>((r.t_k + params.sync0_shift_ns - start) / T);
    if (n >= sync0[0].size()) continue;
    truth.push_back(static_cast<double>(r.t_k_mono - (sync0[0][n] - params.sync0_shift_ns)));
    measured.push_back(r.phase_error_ns);
  }
  const PhaseStats tr = stats_of(truth), me = stats_of(measured);
  std::printf("[ figure ] DC phase error t_k vs SYNC0 (true, from the simulator's SYNC0 instants): mean %.0f ns, p99 %.0f ns, max %.0f ns over %zu cycles\n",
              tr.mean, tr.p99, tr.max, tr.n);
  std::printf("[ figure ] DC phase error as the master measures it: mean %.0f ns, p99 %.0f ns, max %.0f ns\n", me.mean, me.p99, me.max);
  ASSERT_GT(tr.n, 1000u);
  // The bound: 5 % of the cycle. A frame sent at the planned time then still reaches every slave
  // well before its SYNC0, and no target is applied a cycle early or late.
  EXPECT_LT(std::abs(tr.mean), 0.05 * static_cast<double>(T));
  EXPECT_LT(tr.p99, 0.05 * static_cast<double>(T));
  EXPECT_LT(std::abs(me.mean - tr.mean), 0.02 * static_cast<double>(T)) << "the master's own measure agrees with the truth";
}

// Fault rows: the cycle of the reaction follows from the frame the simulator acts on. Cyclic frame
// F (counted from 1 by the simulator) is sent by the master's transmit() in cycle F − 1.
struct FaultRun {
  std::unique_ptr<EthercatBus> bus;
  std::unique_ptr<NetnsMaster> m;
};
constexpr std::uint64_t kInjectAt = 600;  // well after OP (lead 20 + lock 50 + ESM)
/// Runs the master against a simulator started with `sim_args`. The run counts only if the
/// machine kept its premise: no fault and no lost frame in the 10 cycles before the injection
/// (a loaded machine can stall the simulator for milliseconds). Up to three runs, each said.
FaultRun run_with(EcatNetns& t, std::uint64_t cycles, const std::vector<std::string>& sim_args) {
  for (int attempt = 1;; ++attempt) {
    t.stop_sim();
    t.start_sim(2, sim_args);
    FaultRun f;
    f.bus = t.make_bus(rt::kNanosPerMilli);
    f.bus->activate();
    f.m = std::make_unique<NetnsMaster>(*f.bus, t.clock);
    const rt::StatsSummary s = f.m->run(cycles);
    print_summary(*f.m, s, *f.bus);
    const auto& r = f.m->records();
    bool premise = f.m->cycles_run() > kInjectAt && r[kInjectAt - 1].frames_lost == r[kInjectAt - 11].frames_lost &&
                   r[kInjectAt - 1].phase == drivers::ethercat::StartupPhase::kOperational;
    for (std::size_t i = 0; i < f.m->events.size(); ++i) premise = premise && f.m->events.at(i).cycle >= kInjectAt - 1;
    if (premise || attempt == 3) {
      if (!premise) ADD_FAILURE() << "the machine never kept the premise (frames lost before the injection) in 3 runs";
      return f;
    }
    std::printf("[ load ] run %d: frames lost or a fault before the injection; the run is repeated\n", attempt);
  }
}

TEST_F(EcatNetns, LostFramesFaultAtTheLimitAndTheTimeIsMeasured) {
  FaultRun f = run_with(*this, 800, {"--drop", std::to_string(kInjectAt) + ":5"});
  const auto* e = f.m->events.first(rt::EventCode::kFrameLost);
  ASSERT_NE(e, nullptr) << f.m->events.describe();
  const std::uint64_t sent = kInjectAt - 1;
  EXPECT_EQ(e->cycle, sent + params.lost_frame_limit) << "missed in receive() of cycles F, F+1, F+2";
  const CycleRecord& lost = f.m->records()[sent];
  const CycleRecord& fault = f.m->records()[e->cycle];
  std::printf("[ figure ] lost frame -> bus fault: %llu cycles, %.3f ms (frame sent at cycle %llu, fault in cycle %llu)\n",
              static_cast<unsigned long long>(e->cycle - sent), rt::to_seconds(fault.t_k - lost.t_k) * 1e3,
              static_cast<unsigned long long>(sent), static_cast<unsigned long long>(e->cycle));
  EXPECT_EQ(fault.status, drivers::BusStatus::kFault);
}

TEST_F(EcatNetns, WrongWorkingCounterFaultsAtTheLimit) {
  FaultRun f = run_with(*this, 700, {"--wrong-wkc", std::to_string(kInjectAt) + ":10"});
  const auto* e = f.m->events.first(rt::EventCode::kWorkingCounter);
  ASSERT_NE(e, nullptr) << f.m->events.describe();
  EXPECT_EQ(e->cycle, kInjectAt - 1 + params.wkc_error_limit);
  EXPECT_EQ(e->value, 3.0);
  EXPECT_EQ(e->limit, 6.0);
}

TEST_F(EcatNetns, SlaveToSafeOpIsNamedWithItsAlCodeInTheNextCycle) {
  FaultRun f = run_with(*this, 700, {"--safe-op", std::to_string(kInjectAt) + ":1:0x001A"});
  const auto* e = f.m->events.first(rt::EventCode::kSlaveStateChange);
  ASSERT_NE(e, nullptr) << f.m->events.describe();
  EXPECT_EQ(e->cycle, kInjectAt) << "the frame that finds it in SAFE-OP comes back in the next receive()";
  EXPECT_EQ(e->axis, 1);
  EXPECT_EQ(static_cast<std::uint16_t>(e->limit), drivers::ethercat::al_code::kSynchronizationError);
}

TEST_F(EcatNetns, LinkDownIsNamedAndFaultsAsLostFrames) {
  FaultRun f = run_with(*this, 800, {"--link-down", std::to_string(kInjectAt) + ":300"});
  const auto* down = f.m->events.first(rt::EventCode::kLinkDown);
  const auto* lost = f.m->events.first(rt::EventCode::kFrameLost);
  ASSERT_NE(down, nullptr) << f.m->events.describe();
  ASSERT_NE(lost, nullptr);
  // Frame F still returns; the link goes down behind it, so F+1 (sent in cycle F) is the first lost.
  EXPECT_EQ(down->cycle, kInjectAt + 1);
  EXPECT_EQ(lost->cycle, kInjectAt + params.lost_frame_limit);
}

TEST_F(EcatNetns, MismatchingIdentityIsRefusedNamingItsPosition) {
  start_sim(2, {"--identity", "1:0x00000C0D:0x0000BEEF"});
  auto bus = make_bus(rt::kNanosPerMilli);
  try {
    bus->activate();
    FAIL() << "accepted a slave the configuration does not name";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("position 1"), std::string::npos) << e.what();
  }
}

TEST_F(EcatNetns, TsharkDecodesTheCaptureWithoutMalformedFrames) {
  if (std::system("command -v tshark >/dev/null && command -v dumpcap >/dev/null") != 0) {
    GTEST_SKIP() << "tshark not installed (tools/setup-debian.sh installs it)";
  }
  const std::string pcap = ::testing::TempDir() + "ecat_" + pair.master_ns() + ".pcapng";
  std::remove(pcap.c_str());
  test::BackgroundProcess dump("/usr/sbin/ip", {"netns", "exec", pair.master_ns(), "dumpcap", "-q", "-i", pair.master_if(), "-w", pcap},
                               pcap + ".log");
  for (int i = 0; i < 100 && !std::ifstream(pcap).good(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  start_sim(2);
  {
    auto bus = make_bus(rt::kNanosPerMilli);
    params.dc_static_frames = 200;
    bus->activate();
    NetnsMaster m(*bus, clock);
    m.run(400);
    bus->deactivate();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  dump.terminate();
  const auto count = [&](const std::string& filter) { return test::tshark_count(pcap, filter); };
  const long all = count("frame");
  const long malformed = count("_ws.malformed || _ws.expert.severity == error");
  const long foreign = count("not ecatf");
  const long lrw = count("ecat.cmd == 12");
  const long coe = count("ecat_mailbox.coe");
  const long sdo_segments = count("ecat_mailbox.coe.sdoccsus || ecat_mailbox.coe.sdoccsds");
  std::printf("[ diag ] capture %s: %ld frames, %ld malformed, %ld not EtherCAT, %ld with LRW, %ld with CoE, %ld SDO segments\n",
              pcap.c_str(), all, malformed, foreign, lrw, coe, sdo_segments);
  EXPECT_GT(all, 800);
  EXPECT_EQ(malformed, 0);
  EXPECT_EQ(foreign, 0) << "nothing but EtherCAT on the pair";
  EXPECT_GE(lrw, 2 * 350) << "the cyclic LRW, out and back";
  EXPECT_GT(coe, 20) << "CoE SDO during set-up";
}

}  // namespace
}  // namespace motion::netns
