// dds-bench: motiond's telemetry path under load, as a benchmark (not a test).
//
// An RT thread at the cycle period (SCHED_FIFO when permitted) fills CycleTelemetry for N axes
// into an SPSC queue, as the daemon's loop does; a publisher thread drains it into MotiondDds.
// Phase 1 runs without any subscriber, phase 2 with a recorder in a separate process (forked
// before any DDS state exists). Reported: share of cycles delivered to the recorder, latency
// from t_k to receipt (p50/p99/max), and the RT thread's wake latency p99 in both phases.

#include <pthread.h>
#include <sched.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "dds/motion_client.hpp"
#include "dds/motiond_dds.hpp"
#include "rt/histogram.hpp"
#include "rt/spsc_queue.hpp"

namespace {

using motion::rt::Nanos;
namespace mdds = motion::dds;

Nanos now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Nanos>(ts.tv_sec) * motion::rt::kNanosPerSecond + ts.tv_nsec;
}

struct Options {
  double duration_s = 60.0;
  int axes = 6;
  double rate_hz = 1000.0;
  int batch = 1;
  int decimation = 1;
  int priority = 80;
  int publisher_priority = 0;
  int recorder_priority = 0;
  int cpu = -1;
  int domain = 0;
};

struct RecorderResult {
  std::uint64_t received = 0;      // distinct cycles inside the window
  std::uint64_t window = 0;        // cycles published inside the window
  Nanos p50 = 0, p99 = 0, max = 0;  // t_k → receipt, every cycle in the window
  Nanos last_p50 = 0, last_p99 = 0;  // the same for the newest cycle of each batch
};

// Child process: records until the parent sends the window [k0, k1], then reports on it.
void run_recorder(const Options& o, int go_fd, int result_fd) {
  std::uint64_t window[2];
  char go = 0;
  if (read(go_fd, &go, 1) != 1) _exit(1);
  if (o.recorder_priority > 0) {
    // Set before Fast DDS starts its threads, which inherit it.
    sched_param sp{};
    sp.sched_priority = o.recorder_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) std::fprintf(stderr, "dds-bench: recorder stays SCHED_OTHER\n");
  }
  mdds::force_inter_process_delivery();
  mdds::ParticipantConfig pc;
  pc.domain_id = o.domain;
  pc.name = "recorder";
  mdds::Participant participant(pc);

  std::mutex m;
  std::vector<std::pair<std::uint64_t, Nanos>> samples;  // cycle, latency
  std::vector<std::pair<std::uint64_t, Nanos>> newest;
  samples.reserve(static_cast<std::size_t>(o.duration_s * o.rate_hz * 1.2) + 1000);
  mdds::MotionClient::Options co;
  co.reliable_state = true;
  co.state_depth = 256;
  co.on_state = [&](const mdds::StateSample& s) {
    const Nanos t = now_ns();
    std::lock_guard<std::mutex> lock(m);
    for (const auto& c : s.cycles) samples.emplace_back(c.cycle, t - c.t_k);
    if (!s.cycles.empty()) newest.emplace_back(s.cycles.back().cycle, t - s.cycles.back().t_k);
  };
  mdds::MotionClient client(participant, co);
  if (read(go_fd, window, sizeof window) != static_cast<ssize_t>(sizeof window)) _exit(1);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the tail arrive

  RecorderResult r;
  // Exact percentiles from the sorted samples: batching puts latencies beyond any fixed bin range.
  std::vector<Nanos> all, last;
  std::vector<bool> seen(window[1] - window[0] + 1, false);
  {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& [k, lat] : samples) {
      if (k < window[0] || k > window[1]) continue;
      if (!seen[k - window[0]]) {
        seen[k - window[0]] = true;
        ++r.received;
        all.push_back(lat);
      }
    }
    for (const auto& [k, lat] : newest) {
      if (k >= window[0] && k <= window[1]) last.push_back(lat);
    }
  }
  r.window = window[1] - window[0] + 1;
  auto percentile = [](std::vector<Nanos>& v, double p) -> Nanos {
    if (v.empty()) return 0;
    const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
    return v[i];
  };
  r.p50 = percentile(all, 0.5);
  r.p99 = percentile(all, 0.99);
  r.max = all.empty() ? 0 : *std::max_element(all.begin(), all.end());
  r.last_p50 = percentile(last, 0.5);
  r.last_p99 = percentile(last, 0.99);
  if (write(result_fd, &r, sizeof r) != static_cast<ssize_t>(sizeof r)) _exit(1);
  _exit(0);
}

struct Loop {
  const Options& o;
  Nanos period;
  motion::rt::SpscQueue<mdds::CycleTelemetry, 1024> queue;
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> cycle{0};
  std::mutex hist_mutex;
  motion::rt::Histogram wake{motion::rt::kNanosPerMicro};
  bool realtime = false;

  explicit Loop(const Options& opt) : o(opt), period(motion::rt::from_seconds(1.0 / opt.rate_hz)) {}

  void rt_thread() {
    sched_param sp{};
    sp.sched_priority = o.priority;
    realtime = o.priority > 0 && pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
    if (o.cpu >= 0) {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(o.cpu, &set);
      pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    }
    Nanos next = now_ns();
    std::uint64_t k = 0;
    while (!stop.load(std::memory_order_relaxed)) {
      next += period;
      timespec ts{static_cast<time_t>(next / motion::rt::kNanosPerSecond), static_cast<long>(next % motion::rt::kNanosPerSecond)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
      const Nanos woke = now_ns();
      mdds::CycleTelemetry t;
      t.cycle = k;
      t.t_k = next;
      t.measured = woke;
      t.group_state = mdds::GroupState::kMoving;
      t.axis_count = static_cast<std::uint8_t>(o.axes);
      const double s = motion::rt::to_seconds(next);
      for (int i = 0; i < o.axes; ++i) {
        auto& a = t.axes[static_cast<std::size_t>(i)];
        a.reference_rad = std::sin(s + i);
        a.position_rad = a.reference_rad - 1e-3;
        a.velocity_rad_s = std::cos(s + i);
        a.following_error_rad = 1e-3;
        a.drive_state = 4;
        a.mode = 8;
      }
      queue.try_push(t);
      {
        // Uncontended in practice (the reader takes it only between phases); keeps TSan quiet.
        std::lock_guard<std::mutex> lock(hist_mutex);
        wake.record(woke - next);
      }
      cycle.store(k, std::memory_order_relaxed);
      ++k;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"dds-bench: delivery and latency of motiond's telemetry over DDS (SHM + loopback)"};
  app.add_option("--duration", o.duration_s, "seconds per phase")->check(CLI::PositiveNumber);
  app.add_option("--axes", o.axes, "axes per cycle")->check(CLI::Range(1, 8));
  app.add_option("--rate", o.rate_hz, "cycle rate (Hz)")->check(CLI::PositiveNumber);
  app.add_option("--batch", o.batch, "cycles per motiond/state message")->check(CLI::Range(1, 100));
  app.add_option("--decimation", o.decimation, "publish every Nth cycle")->check(CLI::PositiveNumber);
  app.add_option("--priority", o.priority, "SCHED_FIFO priority of the cycle thread (0 = SCHED_OTHER)");
  app.add_option("--cpu", o.cpu, "pin the cycle thread");
  app.add_option("--recorder-priority", o.recorder_priority,
                 "SCHED_FIFO priority of the recorder process, all its threads (0 = SCHED_OTHER)");
  app.add_option("--publisher-priority", o.publisher_priority, "SCHED_FIFO priority of the publisher thread (0 = SCHED_OTHER)");
  app.add_option("--domain", o.domain, "DDS domain")->check(CLI::Range(0, 232));
  CLI11_PARSE(app, argc, argv);

  int go[2], result[2];
  if (pipe(go) != 0 || pipe(result) != 0) return 1;
  const pid_t child = fork();
  if (child == 0) {
    close(go[1]);
    close(result[0]);
    run_recorder(o, go[0], result[1]);
  }
  close(go[0]);
  close(result[1]);

  mdds::force_inter_process_delivery();
  mdds::MotiondDdsSetup setup;
  setup.participant.domain_id = o.domain;
  setup.period_ns = motion::rt::from_seconds(1.0 / o.rate_hz);
  setup.telemetry.state_batch = o.batch;
  setup.telemetry.state_decimation = o.decimation;
  for (int i = 0; i < o.axes; ++i) {
    setup.validation.axes.push_back(mdds::AxisLimits{"a" + std::to_string(i + 1), -3.0, 3.0, 3.0, 10.0, 100.0});
  }
  auto node = std::make_unique<mdds::MotiondDds>(setup, [](const mdds::Command&) { return true; });

  Loop loop(o);
  std::atomic<bool> publishing{true};
  std::thread rt([&] { loop.rt_thread(); });
  bool publisher_rt = false;
  std::thread publisher([&] {
    if (o.publisher_priority > 0) {
      sched_param sp{};
      sp.sched_priority = o.publisher_priority;
      publisher_rt = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
    }
    mdds::CycleTelemetry t;
    while (publishing.load()) {
      bool any = false;
      while (loop.queue.try_pop(t)) {
        node->publish_cycle(t);
        any = true;
      }
      if (!any) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });

  auto phase = [&](const char* name) {
    {
      std::lock_guard<std::mutex> lock(loop.hist_mutex);
      loop.wake.reset();
    }
    std::fprintf(stderr, "%s: %.0f s ...\n", name, o.duration_s);
    std::this_thread::sleep_for(std::chrono::duration<double>(o.duration_s));
    std::lock_guard<std::mutex> lock(loop.hist_mutex);
    return std::make_pair(loop.wake.percentile(0.99), loop.wake.max());
  };

  const auto [alone_p99, alone_max] = phase("phase 1, no subscriber");
  char g = 1;
  if (write(go[1], &g, 1) != 1) return 1;
  // The measured window opens once the recorder's reader has matched, plus a settling second.
  for (int i = 0; i < 200 && node->state_readers() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (node->state_readers() == 0) std::fprintf(stderr, "dds-bench: the recorder did not match within 10 s\n");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const std::uint64_t k0 = loop.cycle.load() + 1;
  const auto [sub_p99, sub_max] = phase("phase 2, recorder subscribed");
  const std::uint64_t k1 = loop.cycle.load();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the publisher drains the queue
  const std::uint64_t window[2] = {k0, k1};
  if (write(go[1], window, sizeof window) != static_cast<ssize_t>(sizeof window)) return 1;
  RecorderResult r;
  const bool got = read(result[0], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
  waitpid(child, nullptr, 0);
  loop.stop = true;
  rt.join();
  publishing = false;
  publisher.join();
  const auto counters = node->publisher_counters();
  node.reset();
  if (!got) {
    std::fprintf(stderr, "dds-bench: the recorder reported nothing\n");
    return 1;
  }

  const double share = r.window ? static_cast<double>(r.received) / static_cast<double>(r.window) : 0.0;
  std::printf("dds-bench: %d axes at %.0f Hz, %.0f s per phase, batch %d, decimation %d, cycle thread %s, publisher %s\n", o.axes,
              o.rate_hz, o.duration_s, o.batch, o.decimation, loop.realtime ? "SCHED_FIFO" : "SCHED_OTHER",
              publisher_rt ? "SCHED_FIFO" : "SCHED_OTHER");
  std::printf("delivered to recorder   %llu / %llu cycles = %.4f %%  (goal >= 99.9 %%)\n",
              static_cast<unsigned long long>(r.received), static_cast<unsigned long long>(r.window), 100.0 * share);
  std::printf("latency t_k -> receipt  p50 %.3f ms  p99 %.3f ms  max %.3f ms  (goal p99 <= 2 ms)\n", static_cast<double>(r.p50) / 1e6,
              static_cast<double>(r.p99) / 1e6, static_cast<double>(r.max) / 1e6);
  std::printf("newest of each batch    p50 %.3f ms  p99 %.3f ms\n", static_cast<double>(r.last_p50) / 1e6,
              static_cast<double>(r.last_p99) / 1e6);
  std::printf("wake latency p99        %.1f us without subscriber, %.1f us with (max %.1f / %.1f us)\n",
              static_cast<double>(alone_p99) / 1e3, static_cast<double>(sub_p99) / 1e3, static_cast<double>(alone_max) / 1e3,
              static_cast<double>(sub_max) / 1e3);
  std::printf("publisher               %llu batches, %llu write drops, %llu cycles lost before publishing, queue drops %llu\n\n",
              static_cast<unsigned long long>(counters.state_batches), static_cast<unsigned long long>(counters.state_write_drops),
              static_cast<unsigned long long>(counters.cycle_gaps), static_cast<unsigned long long>(loop.queue.dropped()));
  return 0;
}
