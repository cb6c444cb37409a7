// motiond itself on vcan: the daemon boots the simulated drives, enables them and runs its
// program with its control laws over CANopen, and the drives' own safety (1016h, 6007h) stops
// them when the daemon is killed. Each scenario writes the daemon's config, log, exit summary
// and candump into its directory.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/hil/hil_fixture.hpp"

namespace motion::hil {
namespace {

constexpr double kCountsPerRev = 131072.0;  // motion-drive-sim's encoder

struct DaemonPlan {
  // Inside user-mode Linux a system call costs ~35 µs, and the daemon's cycle, the drives and
  // candump share one emulated CPU: at 1 kHz they would leave the daemon's own non-RT threads
  // (log, READY, telemetry) almost nothing. The daemon runs its bus at 500 Hz here; the CANopen
  // exchange per SYNC is the same, and the test master's scenarios keep 1 kHz.
  int period_us = 2000;
  std::vector<int> nodes = {1, 2};
  std::string mode = "csp";                   // csp or cst
  std::vector<std::vector<double>> waypoints;  // empty: no program
  double move_time_s = 1.0;
  double dwell_s = 0.2;
};

// The daemon's config for a scenario: the HIL's scheduling (loop at 90, above the drives), no
// DDS, the flight recorder in the scenario's directory, 10 missed cycles before feedback is
// stale (a VM stall of a few ms must not end a run), and the drives' plant as the model.
std::string daemon_config(const DaemonPlan& plan, const std::string& dir) {
  std::ostringstream y;
  y << "clock: real\nrt:\n  period_us: " << plan.period_us << "\n  shift_us: 0\n  priority: 90\n"
    << "dds: {enabled: false}\n"
    << "recorder: {directory: " << dir << "}\n"
    << "axes:\n";
  for (const int n : plan.nodes) {
    y << "  - name: a" << n << "\n"
      << "    torque_limit_nm: 3.0\n    velocity_limit_rad_s: 6.0\n    acceleration_limit_rad_s2: 60.0\n"
      << "    jerk_limit_rad_s3: 2000.0\n    position_min_rad: -30.0\n    position_max_rad: 30.0\n"
      << "    following_error_limit_rad: 0.2\n    encoder_counts_per_rev: " << kCountsPerRev << "\n"
      // motion-drive-sim's plant: J = 0.01 kg m², viscous 0.002 N m s, Coulomb 0.05 N m
      << "    inertia_kgm2: 0.01\n"
      << "    friction: {coulomb_nm: 0.05, viscous_nm_s: 0.002}\n"
      << "    can: {node_id: " << n << ", mode: " << plan.mode
      << ", rated_torque_mnm: 1000, heartbeat_producer_ms: 20, heartbeat_consumer_ms: 100}\n";
  }
  y << "buses:\n  - name: can0\n    backend: canopen\n    interface: vcan0\n    bitrate_bps: 1000000\n"
    << "    master_heartbeat_ms: 10\n    drive_consumer_time_ms: 1000\n    boot_timeout_ms: 1500\n"
    << "    stale_after_cycles: 10\n    axes: [";
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) y << (i ? ", " : "") << "a" << plan.nodes[i];
  y << "]\ngroups:\n  - name: g\n    axes: [";
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) y << (i ? ", " : "") << "a" << plan.nodes[i];
  y << "]\n";
  if (plan.mode == "cst") {
    // Computed torque on the independent-axes model, Kp = ωn², Kd = 2ζωn with ωn = 30 rad/s,
    // ζ = 1, with friction feedforward from the axes' friction.
    y << "    law: ctc\n    friction_feedforward: true\n    ctc:\n      gains:\n";
    for (std::size_t i = 0; i < plan.nodes.size(); ++i) y << "        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}\n";
  } else {
    y << "    law: pid\n    pid:\n      gravity_feedforward: false\n      gains:\n";
    for (std::size_t i = 0; i < plan.nodes.size(); ++i) y << "        - {kp: 2.0, ki: 0.0, kd: 0.05}\n";
  }
  if (!plan.waypoints.empty()) {
    y << "program:\n  group: g\n  waypoints:\n";
    for (const auto& w : plan.waypoints) {
      y << "    - [";
      for (std::size_t i = 0; i < w.size(); ++i) y << (i ? ", " : "") << w[i];
      y << "]\n";
    }
    y << "  move_time_s: " << plan.move_time_s << "\n  dwell_s: " << plan.dwell_s << "\n  repeat: false\n";
  }
  return y.str();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class HilDaemon : public Hil {
 protected:
  // Starts motiond on `plan` with its log in the scenario's directory and NOTIFY_SOCKET set.
  std::unique_ptr<Process> start_daemon(const DaemonPlan& plan, const std::vector<std::string>& extra, const std::string& tag) {
    const std::string config = dir_ + "/" + tag + ".yaml";
    std::ofstream(config) << daemon_config(plan, dir_);
    std::vector<std::string> argv = {"env", "NOTIFY_SOCKET=" + notify_->path(), bin_dir() + "/motiond", "--config", config,
                                     "--stats-json", dir_ + "/" + tag + ".json"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return std::make_unique<Process>(argv, dir_ + "/" + tag + ".log");
  }
  bool told_ready() {
    for (const auto& m : notify_->messages()) {
      if (m.find("READY=1") != std::string::npos) return true;
    }
    return false;
  }
  bool wait_ready(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (told_ready()) return true;
      std::this_thread::sleep_for(20ms);
    }
    return told_ready();
  }
  nlohmann::json summary(const std::string& tag) { return nlohmann::json::parse(read_file(dir_ + "/" + tag + ".json")); }
  void SetUp() override {
    Hil::SetUp();
    notify_ = std::make_unique<NotifySocket>(dir_ + "/notify.sock");
  }
  std::unique_ptr<NotifySocket> notify_;
};

// The target position (607Ah, counts) of each RPDO to `node` on the wire, CSP mapping 6040h + 607Ah.
std::vector<std::int32_t> csp_targets(const std::vector<DumpFrame>& d, int node) {
  std::vector<std::int32_t> out;
  for (const auto& f : d) {
    if (f.error || f.id != 0x200u + static_cast<unsigned>(node) || f.data.size() != 6) continue;
    out.push_back(static_cast<std::int32_t>(static_cast<std::uint32_t>(f.data[2]) | (static_cast<std::uint32_t>(f.data[3]) << 8) |
                                            (static_cast<std::uint32_t>(f.data[4]) << 16) | (static_cast<std::uint32_t>(f.data[5]) << 24)));
  }
  return out;
}

TEST_F(HilDaemon, MotiondCspProgramOnCan) {
  sim({1, 2});
  DaemonPlan plan;
  plan.waypoints = {{1.0, -1.0}, {0.0, 0.0}};
  auto daemon = start_daemon(plan, {"--duration", "3.5"}, "motiond");
  const int rc = daemon->wait_exit(30.0);
  std::printf("%s", read_file(dir_ + "/motiond.log").c_str());
  ASSERT_EQ(rc, 0);
  EXPECT_TRUE(told_ready()) << "READY=1 after clean cycles with the bus operational";
  const auto s = summary("motiond");
  EXPECT_EQ(s["faults"].get<int>(), 0);
  // The drive closes the loop on motiond's reference; motiond's following error is the
  // reference against the drive's reported position: a cycle's step of a 1 rad quintic move in
  // 1 s is at most 1.875 rad/s × 2 ms, plus the drive's own lag.
  EXPECT_LT(s["max_following_error_rad"].get<double>(), 0.02);
  std::printf("[ figure ] motiond CSP on CAN: max following error %.2e rad, %d cycles, %d overruns\n",
              s["max_following_error_rad"].get<double>(), s["cycles"].get<int>(), s["overruns"].get<int>());
  const auto d = dump();
  // On the wire (candump keeps axis 0's RPDO): node 1's targets rise to the first waypoint,
  // 1 rad, and come back to 0.
  const auto t = csp_targets(d, 1);
  ASSERT_FALSE(t.empty());
  const auto peak = *std::max_element(t.begin(), t.end());
  EXPECT_NEAR(peak / kCountsPerRev * 2.0 * M_PI, 1.0, 1e-3);
  EXPECT_NEAR(t.back() / kCountsPerRev * 2.0 * M_PI, 0.0, 1e-3);
  int syncs = 0;
  for (const auto& f : d) syncs += (!f.error && f.id == 0x080) ? 1 : 0;
  EXPECT_NEAR(syncs, s["cycles"].get<int>(), 0.02 * s["cycles"].get<double>()) << "one SYNC per cycle";
}

TEST_F(HilDaemon, MotiondCstComputedTorqueOnCan) {
  sim({1, 2});
  DaemonPlan plan;
  plan.mode = "cst";
  plan.waypoints = {{1.0, -1.0}, {0.0, 0.0}};
  auto daemon = start_daemon(plan, {"--duration", "3.5"}, "motiond");
  const int rc = daemon->wait_exit(30.0);
  std::printf("%s", read_file(dir_ + "/motiond.log").c_str());
  ASSERT_EQ(rc, 0);
  const auto s = summary("motiond");
  EXPECT_EQ(s["faults"].get<int>(), 0);
  // Torque from computed torque on the drives' plant model, the loop closed through the bus
  // (feedback one cycle old): the error stays a small fraction of the 1 rad moves.
  EXPECT_LT(s["max_following_error_rad"].get<double>(), 0.05);
  for (const auto& a : s["axes"]) EXPECT_LT(a["rms_error_rad"].get<double>(), 0.01) << a["name"];
  std::printf("[ figure ] motiond CST computed torque on CAN: max following error %.2e rad, RMS %.2e / %.2e rad\n",
              s["max_following_error_rad"].get<double>(), s["axes"][0]["rms_error_rad"].get<double>(),
              s["axes"][1]["rms_error_rad"].get<double>());
}

TEST_F(HilDaemon, Row4MotiondNodeNeverBoots) {
  capture("0:0,#FFFFFFFF");  // every frame: nothing but boot traffic may be sent
  sim({1});
  sim({3}, {"--silent"});
  DaemonPlan plan;
  plan.nodes = {1, 3};
  plan.waypoints = {{1.0, 1.0}};
  auto daemon = start_daemon(plan, {"--duration", "5"}, "motiond");
  const int rc = daemon->wait_exit(30.0);
  const std::string log = read_file(dir_ + "/motiond.log");
  std::printf("%s", log.c_str());
  EXPECT_NE(rc, 0);
  EXPECT_NE(rc, -1) << "motiond must give up at its boot deadline";
  EXPECT_NE(log.find("node(s) 3 did not boot"), std::string::npos);
  EXPECT_FALSE(told_ready()) << "systemd is never told READY";
  for (const auto& f : dump()) {
    EXPECT_FALSE(!f.error && f.id >= 0x180 && f.id < 0x580) << "no PDO may be sent: " << std::hex << f.id;
    EXPECT_FALSE(!f.error && f.id == 0 && !f.data.empty() && f.data[0] == 0x01) << "no NMT start";
    EXPECT_FALSE(!f.error && f.id == 0x080) << "no SYNC";
  }
}

TEST_F(HilDaemon, Row8MotiondKilledDrivesStopOnTheirOwn) {
  sim({1, 2});
  DaemonPlan plan;
  plan.waypoints = {{12.0, -12.0}};  // a long move: still under way when motiond dies
  plan.move_time_s = 6.0;
  auto daemon = start_daemon(plan, {}, "motiond");
  ASSERT_TRUE(wait_ready(10.0)) << read_file(dir_ + "/motiond.log");
  // Wait until the drives report real speed (606Ch, counts/s).
  std::int32_t v_before = 0;
  for (int i = 0; i < 100 && std::abs(v_before) < kCountsPerRev / 4; ++i) {
    std::this_thread::sleep_for(50ms);
    try {
      v_before = static_cast<std::int32_t>(read(1, 0x606C));
    } catch (const std::exception&) {
    }
  }
  EXPECT_GT(std::abs(v_before), kCountsPerRev / 4) << "moving before the kill";
  const auto kill_time = std::chrono::system_clock::now();
  daemon->kill(SIGKILL);
  // 1016h consumer 1000 ms, then 6007h = quick stop: a ramp of at most 6 rad/s at 125 rad/s², then disabled.
  std::this_thread::sleep_for(1600ms);
  for (const int n : {1, 2}) {
    EXPECT_EQ(read(n, 0x6041) & 0x4F, 0x40u) << "node " << n << " Switch On Disabled by itself";
    EXPECT_EQ(read(n, 0x606C), 0u) << "node " << n << " stopped";
  }
  // A restarted motiond (no program) comes up disabled: the drives stay Switch On Disabled.
  // Its READY is awaited before the next SDO read: a second client on the node's SDO channel
  // while motiond configures the node would garble both transfers.
  DaemonPlan idle = plan;
  idle.waypoints.clear();
  notify_->forget();
  auto again = start_daemon(idle, {"--duration", "3"}, "restart");
  ASSERT_TRUE(wait_ready(10.0)) << read_file(dir_ + "/restart.log");
  for (const int n : {1, 2}) EXPECT_EQ(read(n, 0x6041) & 0x4F, 0x40u) << "node " << n << " after the restart";
  EXPECT_EQ(again->wait_exit(30.0), 0) << read_file(dir_ + "/restart.log");
  const double t_kill = std::chrono::duration<double>(kill_time.time_since_epoch()).count();
  const auto d = dump();
  for (const unsigned n : {1u, 2u}) {
    const DumpFrame* e = find_frame(d, 0x80 + n, t_kill);
    ASSERT_NE(e, nullptr) << "EMCY 8130h of node " << n;
    EXPECT_EQ(e->data[0] | (e->data[1] << 8), 0x8130);
    // From motiond's last heartbeat on the wire: the drive's consumer time (1016h), plus however
    // late the VM let the drive's 1 ms tick run.
    double last_hb = 0.0;
    for (const auto& x : d) {
      if (!x.error && x.id == 0x77F && x.t_s < e->t_s) last_hb = x.t_s;
    }
    std::printf("[ figure ] node %u: SIGKILL of motiond → EMCY 8130h %.1f ms, its last heartbeat → EMCY %.1f ms\n", n,
                (e->t_s - t_kill) * 1e3, (e->t_s - last_hb) * 1e3);
    EXPECT_GE(e->t_s - last_hb, 1.0) << "not before the consumer time";
    EXPECT_LT(e->t_s - last_hb, 1.6);
  }
}

// True only inside the HIL's user-mode Linux VM, whose clocks are its own: CLOCK_REALTIME may
// be stepped there without touching the host's.
bool inside_user_mode_linux() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("vendor_id", 0) == 0) return line.find("User Mode Linux") != std::string::npos;
  }
  return false;
}

// Steps the VM's CLOCK_REALTIME by `delta` and undoes what is left on destruction, so that a
// failing scenario leaves the clock as it found it (less the time that passed).
class RealtimeSteps {
 public:
  ~RealtimeSteps() {
    if (net_ != 0) step(-net_);
  }
  bool step(rt::Nanos delta) {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    const rt::Nanos t = static_cast<rt::Nanos>(ts.tv_sec) * rt::kNanosPerSecond + ts.tv_nsec + delta;
    ts.tv_sec = static_cast<time_t>(t / rt::kNanosPerSecond);
    ts.tv_nsec = static_cast<long>(t % rt::kNanosPerSecond);
    if (clock_settime(CLOCK_REALTIME, &ts) != 0) return false;
    net_ += delta;
    return true;
  }

 private:
  rt::Nanos net_ = 0;
};

// docs/faults.md row 18 on a real kernel: the VM's CLOCK_REALTIME is stepped by +1 h, −2 h and
// +1 h while motiond runs on the real clock and drives its program over CAN. The loop's deadlines
// are on CLOCK_MONOTONIC, so its cadence holds: it ends its --duration on time, skips no periods
// for the steps, raises no fault, and the SYNCs on the wire keep the period once the steps are
// taken out of candump's (CLOCK_REALTIME) stamps, which show exactly the three steps: the
// injection was real.
TEST_F(HilDaemon, Row18RealtimeStepsDoNotMoveTheCadence) {
  ASSERT_TRUE(inside_user_mode_linux()) << "this scenario steps CLOCK_REALTIME: only inside the HIL's VM";
  sim({1, 2});
  DaemonPlan plan;
  plan.waypoints = {{1.0, -1.0}, {0.0, 0.0}};
  constexpr double kDurationS = 4.0;
  constexpr rt::Nanos kStep = 3600 * rt::kNanosPerSecond;
  auto daemon = start_daemon(plan, {"--duration", "4"}, "motiond");
  ASSERT_TRUE(wait_ready(10.0)) << read_file(dir_ + "/motiond.log");
  const rt::Nanos started = rt::monotonic_now();
  RealtimeSteps steps;
  for (const rt::Nanos delta : {kStep, -2 * kStep, kStep}) {
    std::this_thread::sleep_for(500ms);
    ASSERT_TRUE(steps.step(delta)) << "clock_settime: " << std::strerror(errno);
  }
  const int rc = daemon->wait_exit(30.0);
  const double after_ready_s = rt::to_seconds(rt::monotonic_now() - started);
  std::printf("%s", read_file(dir_ + "/motiond.log").c_str());
  ASSERT_EQ(rc, 0) << "a loop on CLOCK_REALTIME would sleep through the −2 h step";
  const auto s = summary("motiond");
  EXPECT_EQ(s["faults"].get<int>(), 0);
  const double period_s = s["period_ns"].get<double>() * 1e-9;
  const double cycles = s["cycles"].get<double>();
  // The loop ran its duration as cycles of its own clock.
  EXPECT_GE(cycles, kDurationS / period_s);
  // A step seen by the loop would skip an hour's worth of periods (1.8 million), more than the
  // whole run has; a VM stall skips a few.
  const double skipped = s["skipped_cycles"].get<double>();
  EXPECT_LT(skipped, kDurationS / period_s);
  const auto d = dump();
  std::vector<double> sync_s;
  for (const auto& f : d) {
    if (!f.error && f.id == 0x080) sync_s.push_back(f.t_s);
  }
  ASSERT_GT(sync_s.size(), 100u);
  EXPECT_NEAR(static_cast<double>(sync_s.size()), cycles, 0.02 * cycles) << "one SYNC per cycle";
  std::vector<long> jumps;
  double wire_s = 0.0;
  std::vector<double> periods;
  for (std::size_t i = 1; i < sync_s.size(); ++i) {
    const double dt = sync_s[i] - sync_s[i - 1];
    const long n = std::lround(dt / rt::to_seconds(kStep));
    if (n != 0) jumps.push_back(n);
    const double undone = dt - static_cast<double>(n) * rt::to_seconds(kStep);
    wire_s += undone;
    periods.push_back(undone);
  }
  EXPECT_EQ(jumps, (std::vector<long>{1, -2, 1})) << "candump's stamps show the three steps";
  std::sort(periods.begin(), periods.end());
  const double median = periods[periods.size() / 2];
  EXPECT_NEAR(median, period_s, 0.1 * period_s) << "the SYNCs keep the period";
  // The time on the wire, steps taken out, is the loop's own account of it: a SYNC per cycle
  // plus the periods it skipped (after VM stalls), to within 5 %.
  const double accounted_s = (static_cast<double>(periods.size()) + skipped) * period_s;
  EXPECT_NEAR(wire_s, accounted_s, 0.05 * accounted_s);
  // And that clock kept monotonic time: the process ended once that time had passed after READY
  // (within the start-up and the stop ramp).
  EXPECT_LT(after_ready_s, accounted_s + 2.0);
  std::printf("[ figure ] row 18: CLOCK_REALTIME stepped +1 h, -2 h, +1 h: %.0f cycles, %d overruns, %.0f skipped; "
              "SYNC period median %.3f ms; %.3f s on the wire for %.3f s accounted\n",
              cycles, s["overruns"].get<int>(), skipped, median * 1e3, wire_s, accounted_s);
}

}  // namespace
}  // namespace motion::hil
