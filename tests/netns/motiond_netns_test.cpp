// motiond itself on an EtherCAT segment: config/examples/ethercat/two_drives.yaml (drive 0 in
// CSP, drive 1 in CST under computed torque) against motion-ecat-sim across a veth pair, the
// daemon in the master's namespace. It must bring the segment to OP with DC locked, report
// READY only then, run its program without a fault, and stop the group when frames are lost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "drivers/ethercat/al_state.hpp"
#include "drivers/ethercat/ethercat_bus_params.hpp"
#include "tests/netns/netns_master.hpp"
#include "tests/netns/veth_pair.hpp"
#include "tests/netns/tshark_count.hpp"
#include "tests/support/dds_domain.hpp"
#include "tests/support/subprocess.hpp"

namespace motion::netns {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The loop cycle of the first fault that lost frames cause (the bus's, or the group's stale
/// feedback), or -1.
long first_lost_frame_fault(const std::string& log) {
  long first = -1;
  for (const char* what : {"fault frame_lost", "fault feedback_stale"}) {
    const auto at = log.find(what);
    if (at == std::string::npos) continue;
    const auto open = log.rfind("[cycle ", at);
    if (open == std::string::npos) continue;
    const long cycle = std::stol(log.substr(open + 7));
    first = first < 0 ? cycle : std::min(first, cycle);
  }
  return first;
}

constexpr long kWholeRun = 1L << 40;

class MotiondEthercat : public ::testing::Test {
 protected:
  void start_sim(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"netns", "exec", pair.segment_ns(), bin_dir() + "/motion-ecat-sim", "--interface",
                                     pair.segment_if(), "--slaves", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    sim_ = std::make_unique<test::BackgroundProcess>("/usr/sbin/ip", args, dir_ + "ecat_sim.log");
  }
  /// The example with this pair's interface; without DDS (the namespace has no network), or with
  /// DDS on `dds_domain` over the master namespace's own loopback and shared memory.
  std::string write_config(int dds_domain = -1) {
    std::string text = read_text(MOTION_CONFIG_SOURCE_DIR "/examples/ethercat/two_drives.yaml");
    const auto replace = [&text](const std::string& key, const std::string& by) {
      const auto at = text.find(key);
      ASSERT_NE(at, std::string::npos) << key;
      text.replace(at, key.size(), by);
    };
    replace("interface: ecat0", "interface: " + pair.master_if());
    text += dds_domain < 0 ? std::string("dds:\n  enabled: false\n") : "dds:\n  domain_id: " + std::to_string(dds_domain) + "\n";
    const std::string path = dir_ + "two_drives.yaml";
    std::ofstream(path) << text;
    return path;
  }
  test::ProcessResult run_motiond(double duration_s) {
    return test::run_process("/usr/sbin/ip", {"netns", "exec", pair.master_ns(), bin_dir() + "/motiond", "--config",
                                              write_config(), "--duration", std::to_string(duration_s), "--stats-json",
                                              dir_ + "stats.json"});
  }
  nlohmann::json stats() { return nlohmann::json::parse(read_text(dir_ + "stats.json")); }

  struct Outcome {
    test::ProcessResult process;
    nlohmann::json stats;
  };
  /// Runs motiond for 4 s against a simulator started with `sim_args`, at the example's limits.
  /// The run counts if no frame was lost before loop cycle `premise_until`: a loaded machine
  /// without PREEMPT_RT delays the veth's soft interrupts by milliseconds now and then, and
  /// three frames in a row are a fault, rightly. Up to three runs, each repeat said; a test
  /// whose runs never kept the premise fails.
  Outcome run_counted(const std::vector<std::string>& sim_args, long premise_until) {
    Outcome o;
    for (int attempt = 1; attempt <= 3; ++attempt) {
      sim_.reset();
      start_sim(sim_args);
      o.process = run_motiond(4.0);
      o.stats = stats();
      const long lost = first_lost_frame_fault(o.process.output);
      if (lost < 0 || lost >= premise_until) return o;
      std::printf("[ load ] run %d: frames lost at loop cycle %ld, before the test's own events; the run is repeated\n",
                  attempt, lost);
    }
    ADD_FAILURE() << "the machine never kept the premise (no frame lost before the test's events) in 3 runs";
    return o;
  }

  /// `motionctl --json stats` in the master's namespace, parsed (null when it failed).
  nlohmann::json ctl_stats(int domain) {
    const test::ProcessResult r = test::run_process(
        "/usr/sbin/ip", {"netns", "exec", pair.master_ns(), bin_dir() + "/motionctl", "--domain", std::to_string(domain),
                         "--timeout", "10", "--json", "stats"});
    if (r.exit_code != 0) {
      ADD_FAILURE() << "motionctl stats: " << r.output;
      return nullptr;
    }
    const auto at = r.output.find('{');
    return at == std::string::npos ? nlohmann::json(nullptr) : nlohmann::json::parse(r.output.substr(at), nullptr, false);
  }

  VethPair pair;
  std::string dir_ = ::testing::TempDir() + "motiond_ecat_" + pair.master_if() + "_";
  std::unique_ptr<test::BackgroundProcess> sim_;
};

TEST_F(MotiondEthercat, ExampleRunsCspAndCstOnSimulatedSlaves) {
  const Outcome o = run_counted({}, kWholeRun);
  const test::ProcessResult& r = o.process;
  const nlohmann::json& s = o.stats;
  std::printf("%s", r.output.c_str());
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(s["faults"].get<int>(), 0);
  EXPECT_NE(r.output.find("ready:"), std::string::npos) << "READY once the segment is operational";
  // a0, CSP: its target acts two cycles after t_k (one to reach the drive, one to be sampled at
  // SYNC0), so it lags the reference by v·2T, at most (15/8)·(2 rad / 1 s)·2 ms = 7.5e-3 rad at
  // the quintic's peak speed; the RMS stays below that. a1, CST: computed torque on the drive's
  // inertia with the simulated drive's Coulomb friction (0.05 N m) unmodelled; the loop's
  // stiffness J·ωn² = 0.01·30² N m/rad holds that to 5.6e-3 rad, twice that bounds the RMS.
  const double period_s = 1e-3;
  const double csp_bound = 15.0 / 8.0 * 2.0 / 1.0 * 2.0 * period_s;
  const double cst_bound = 2.0 * 0.05 / (0.01 * 30.0 * 30.0);
  ASSERT_EQ(s["axes"].size(), 2u);
  EXPECT_LT(s["axes"][0]["rms_error_rad"].get<double>(), csp_bound);
  EXPECT_LT(s["axes"][1]["rms_error_rad"].get<double>(), cst_bound);
  std::printf("[ figure ] motiond on EtherCAT: %lld cycles, wake p99 %.1f us, RMS error a0 (csp) %.2e rad, a1 (cst) %.2e rad\n",
              s["cycles"].get<long long>(), s["wake_latency_ns"]["p99"].get<double>() / 1e3,
              s["axes"][0]["rms_error_rad"].get<double>(), s["axes"][1]["rms_error_rad"].get<double>());
}

TEST_F(MotiondEthercat, LostFramesStopTheGroupWithTheirFault) {
  // Cyclic frames from 2500 on are lost for 10 cycles: well after OP, within the program.
  const Outcome o = run_counted({"--drop", "2500:10"}, 2500 - 1 + 3);
  const test::ProcessResult& r = o.process;
  const nlohmann::json& s = o.stats;
  std::printf("%s", r.output.c_str());
  ASSERT_EQ(r.exit_code, 0) << "a bus fault stops the group, not the daemon";
  EXPECT_GE(s["faults"].get<int>(), 1);
  // Frame F is sent in the bus's cycle F − 1; its receive() and the next two find nothing: the
  // bus faults in cycle F − 1 + lost_frame_limit, and the group stops in that cycle. The log
  // counts the loop's cycles, which also count the periods a late wake skipped (no frame).
  const auto at = r.output.find("fault frame_lost");
  ASSERT_NE(at, std::string::npos) << "the fault is named";
  const auto open = r.output.rfind("[cycle ", at);
  ASSERT_NE(open, std::string::npos);
  const long cycle = std::stol(r.output.substr(open + 7));
  const long skipped = s["skipped_cycles"].get<long>();
  EXPECT_GE(cycle, 2500 - 1 + 3);
  EXPECT_LE(cycle, 2500 - 1 + 3 + skipped) << skipped << " cycles skipped";
  const auto stop = r.output.find("[cycle " + std::to_string(cycle) + "] group pair state enabled -> stopping");
  EXPECT_NE(stop, std::string::npos) << "the group stops in the cycle of the fault";
  std::printf("[ figure ] motiond on EtherCAT: frames lost from bus cycle %d; bus fault and group stop in loop cycle %ld "
              "(%ld skipped periods in the run)\n",
              2500 - 1, cycle, skipped);
}

// motiond publishes the DC phase error on motiond/stats, read by motionctl over DDS in the master's
// namespace (its own loopback and shared memory), with the slaves' clocks 100 ppm apart each way
// from the master's. The bounds are the bus's own rules, not figures of a run:
//  - |ε| p99 below dc_lock_threshold_ns: the lock the bus required for 50 cycles before it asked
//    for OP is the lock it keeps in OP;
//  - |mean ε| below one hop delay of the simulator: the lock is type 2, so a constant frequency
//    offset (the drift) leaves no steady phase error; what is left of the mean must be finer than
//    the smallest delay on the segment, one slave's port to the next.
TEST_F(MotiondEthercat, PublishesTheDcPhaseErrorWithSlavesDrifting100ppm) {
  const rt::Nanos hop_delay_ns = 1000;
  const rt::Nanos threshold_ns = drivers::ethercat::EthercatBusParams{}.dc_lock_threshold_ns;
  const int domain = motion::test::reserved_dds_domain();
  sh("ip -n " + pair.master_ns() + " link set lo up");
  nlohmann::json stats;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    sim_.reset();
    start_sim({"--drift-ppm", "100,-100", "--hop-delay-ns", std::to_string(hop_delay_ns)});
    const std::string log = dir_ + "motiond_dds.log";
    test::BackgroundProcess daemon("/usr/sbin/ip",
                                   {"netns", "exec", pair.master_ns(), bin_dir() + "/motiond", "--config", write_config(domain)},
                                   log);
    // OP comes within the first second (SYNC0 lead, 50 locked cycles, the ESM); stats go out once a
    // second with the cycle's copy of every 1000 cycles.
    std::this_thread::sleep_for(std::chrono::seconds(5));
    stats = ctl_stats(domain);
    EXPECT_EQ(daemon.terminate(), 0);
    const long lost = first_lost_frame_fault(read_text(log));
    if (lost < 0) break;
    std::printf("[ load ] run %d: frames lost at loop cycle %ld, before the test's own events; the run is repeated\n", attempt,
                lost);
    if (attempt == 3) ADD_FAILURE() << "the machine never kept the premise (no frame lost) in 3 runs";
  }
  ASSERT_TRUE(stats.is_object());
  ASSERT_EQ(stats["buses"].size(), 1u);
  const nlohmann::json& bus = stats["buses"][0];
  EXPECT_EQ(bus["name"], "ecat0");
  EXPECT_EQ(bus["backend"], "ethercat");
  ASSERT_TRUE(bus["reported"].get<bool>());
  ASSERT_TRUE(bus["dc"].get<bool>());
  ASSERT_EQ(bus["slaves"].size(), 2u);
  for (const auto& sl : bus["slaves"]) EXPECT_EQ(sl["al_state"], "OP") << sl.dump();
  // The cycle copies the figures after its receive(): by then every frame sent has come back or
  // been counted lost, none is in flight.
  EXPECT_EQ(bus["frames_received"].get<std::uint64_t>() + bus["frames_lost"].get<std::uint64_t>(),
            bus["frames_sent"].get<std::uint64_t>());
  const nlohmann::json& e = bus["dc_phase_error_ns"];
  ASSERT_GT(e["count"].get<std::uint64_t>(), 2000u) << "seconds of OP at 1 kHz";
  const double mean = e["mean"].get<double>();
  const double abs_p99 = e["abs_p99"].get<double>();
  // The histogram the subscriber gets adds up to the count.
  std::uint64_t total = e["underflow"].get<std::uint64_t>() + e["overflow"].get<std::uint64_t>();
  for (const auto& c : e["counts"]) total += c.get<std::uint64_t>();
  EXPECT_EQ(total, e["count"].get<std::uint64_t>());
  EXPECT_LT(std::abs(mean), static_cast<double>(hop_delay_ns)) << "mean " << mean << " ns";
  EXPECT_LT(abs_p99, static_cast<double>(threshold_ns)) << "|p99| " << abs_p99 << " ns";
  std::printf("[ figure ] motiond on EtherCAT, slaves at +100/-100 ppm: DC phase error on motiond/stats mean %.0f ns, p01 %lld ns, "
              "p99 %lld ns, |p99| %.0f ns, |max| %lld ns over %llu cycles; rate %.2f ppm; lock restarts %llu; frames lost %llu\n",
              mean, e["p01"].get<long long>(), e["p99"].get<long long>(), abs_p99, e["abs_max"].get<long long>(),
              e["count"].get<unsigned long long>(), bus["dc_rate_ppm"].get<double>(),
              bus["dc_lock_restarts"].get<unsigned long long>(), bus["frames_lost"].get<unsigned long long>());
}

// Wireshark's EtherCAT dissector over a capture of motiond itself driving the simulated slaves
// (the master's end of the pair, set-up and cycle): no malformed frame, nothing but EtherCAT, CoE
// during set-up, and the cyclic LRW cross-checked against motiond's own counters: every cyclic
// frame carries one LRW and passes the capture point out and, unless lost, back; a frame that
// came back too late is counted bad by motiond and still seen here.
TEST_F(MotiondEthercat, TsharkDecodesACaptureOfMotiondWithoutMalformedFrames) {
  if (std::system("command -v tshark >/dev/null && command -v dumpcap >/dev/null") != 0) {
    GTEST_SKIP() << "tshark not installed (tools/setup-debian.sh installs it)";
  }
  const std::string pcap = dir_ + "capture.pcapng";
  std::remove(pcap.c_str());
  test::BackgroundProcess dump("/usr/sbin/ip", {"netns", "exec", pair.master_ns(), "dumpcap", "-q", "-i", pair.master_if(), "-w", pcap},
                               pcap + ".log");
  for (int i = 0; i < 100 && !std::ifstream(pcap).good(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  start_sim();
  const test::ProcessResult r = run_motiond(2.0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  dump.terminate();
  const nlohmann::json bus = stats()["buses"][0];
  const auto count = [&](const std::string& filter) { return test::tshark_count(pcap, filter); };
  const long all = count("frame");
  const long malformed = count("_ws.malformed || _ws.expert.severity == error");
  const long foreign = count("not ecatf");
  const long lrw = count("ecat.cmd == 12");
  const long coe = count("ecat_mailbox.coe");
  const long sent = bus["frames_sent"].get<long>(), received = bus["frames_received"].get<long>();
  const long bad = bus["bad_frames"].get<long>();
  std::printf("[ diag ] capture of motiond: %ld frames, %ld malformed, %ld not EtherCAT, %ld with LRW (motiond: %ld sent, %ld back, "
              "%ld bad), %ld with CoE\n",
              all, malformed, foreign, lrw, sent, received, bad, coe);
  ASSERT_GT(sent, 0);
  EXPECT_EQ(malformed, 0);
  EXPECT_EQ(foreign, 0) << "nothing but EtherCAT on the pair";
  EXPECT_GE(lrw, sent + received) << "every cyclic frame out, and back unless lost";
  // Beyond that only frames back too late, and the last cycle's, back after the loop stopped.
  EXPECT_LE(lrw, sent + received + bad + 1);
  // Set-up writes each drive's PDO mapping by SDO: at least one request and its response per slave.
  EXPECT_GE(coe, 2 * 2);
}

}  // namespace
}  // namespace motion::netns
