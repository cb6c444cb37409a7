// motiond under the systemd notification protocol, with a real unix datagram socket in the
// place of systemd: READY=1 once, WATCHDOG=1 while the loop runs and never after it stalls
// (through the rt.test_stall_after_cycles test hook), STATUS lines, RELOADING=1/READY=1 on SIGHUP.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "config/loader.hpp"
#include "tests/support/text.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Message {
  double t_s;  // since the child started
  std::string text;
};

using motion::test::read_all;
using motion::test::replace_once;

class NotifyHarness {
 public:
  explicit NotifyHarness(const std::string& rt_extra, const std::string& log_interval = "2.0") {
    dir_ = fs::temp_directory_path() / ("motiond_notify_" + std::to_string(getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(dir_);
    std::string yaml(motion::config::embedded_default_yaml());
    // SCHED_FIFO as the service runs (a starved SCHED_OTHER loop on a loaded machine would, rightly,
    // starve the watchdog too); without the right to it motiond runs on and says so.
    yaml = replace_once(yaml, "  stack_prefault_kib: 512\n", "  stack_prefault_kib: 512\n" + rt_extra);
    yaml = replace_once(yaml, "  status_interval_s: 2.0\n", "  status_interval_s: " + log_interval + "\n");
    yaml += "\nrecorder:\n  directory: " + (dir_ / "state").string() + "\n";
    config_ = (dir_ / "motiond.yaml").string();
    std::ofstream(config_) << yaml;

    socket_path_ = (dir_ / "notify").string();
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    EXPECT_GE(fd_, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    socket_path_.copy(addr.sun_path, sizeof(addr.sun_path) - 1);
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  }
  ~NotifyHarness() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(fd_);
    fs::remove_all(dir_);
  }

  /// Starts motiond on the harness's config (or with `args` instead), with NOTIFY_SOCKET naming
  /// the harness's socket, or without it (`advertise` false) as outside systemd.
  void start(std::vector<std::string> args = {}, bool advertise = true) {
    if (args.empty()) args = {"--config", config_};
    args.insert(args.begin(), MOTIOND_PATH);
    start_ = Clock::now();
    pid_ = fork();
    if (pid_ == 0) {
      if (advertise) setenv("NOTIFY_SOCKET", socket_path_.c_str(), 1);
      else unsetenv("NOTIFY_SOCKET");
      setenv("WATCHDOG_USEC", "200000", 1);  // pings due every 100 ms
      unsetenv("WATCHDOG_PID");
      const std::string log = (dir_ / "motiond.log").string();
      if (freopen(log.c_str(), "w", stdout) == nullptr || freopen(log.c_str(), "a", stderr) == nullptr) _exit(126);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(MOTIOND_PATH, argv.data());
      _exit(127);
    }
  }
  /// Waits for the child to exit on its own (SIGKILL after `seconds`), collecting meanwhile.
  int wait_exit(double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > end) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      collect(0.02);
    }
    pid_ = -1;
    collect(0.1);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  /// Writes `text` as a config file in the harness's directory; returns its path.
  std::string write_config(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// Collects datagrams for `seconds`, or until `stop_when` returns true.
  template <class Pred>
  void collect(double seconds, Pred stop_when) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0) continue;
      char buf[4096];
      const ssize_t n = recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) continue;
      const double t = std::chrono::duration<double>(Clock::now() - start_).count();
      std::string text(buf, static_cast<std::size_t>(n));
      while (!text.empty() && text.back() == '\n') text.pop_back();
      messages_.push_back({t, text});
      if (stop_when(messages_.back())) return;
    }
  }
  void collect(double seconds) {
    collect(seconds, [](const Message&) { return false; });
  }

  int stop() {
    kill(pid_, SIGTERM);
    collect(0.3);
    kill(pid_, SIGTERM);  // the second signal also releases a stalled loop
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    collect(0.1);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  pid_t pid() const { return pid_; }
  const std::vector<Message>& messages() const { return messages_; }
  std::string log() const {
    return read_all((dir_ / "motiond.log").string());
  }
  std::string config_path() const { return config_; }

 private:
  static inline int counter_ = 0;
  fs::path dir_;
  std::string config_;
  std::string socket_path_;
  int fd_ = -1;
  pid_t pid_ = -1;
  Clock::time_point start_;
  std::vector<Message> messages_;
};

std::size_t count(const std::vector<Message>& m, const std::string& text) {
  std::size_t n = 0;
  for (const auto& x : m) n += x.text == text;
  return n;
}

/// "cycles N | ..." of a STATUS message, or -1.
long long status_cycles(const Message& m) {
  const std::string prefix = "STATUS=cycles ";
  if (m.text.rfind(prefix, 0) != 0) return -1;
  return std::stoll(m.text.substr(prefix.size()));
}

TEST(SdNotify, ReadyOnceWatchdogWhileRunningNoneAfterStall) {
  // 1 kHz: the loop runs ~1.5 s, then the hook blocks it inside a cycle.
  NotifyHarness h("  ready_after_cycles: 50\n  test_stall_after_cycles: 1500\n");
  h.start();
  h.collect(4.0);
  const std::vector<Message> m = h.messages();  // up to the stop: the stall is released by it
  ASSERT_EQ(h.stop(), 0) << h.log();

  EXPECT_EQ(count(m, "READY=1"), 1u) << h.log();
  // The watchdog was fed while the loop ran: 1.5 s at one ping per 100 ms.
  std::size_t pings_before_stall = 0;
  std::size_t first_frozen = m.size();  // index of the second of two STATUS lines with equal cycles
  long long previous = -1;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const long long c = status_cycles(m[i]);
    if (c >= 0) {
      if (c == previous && first_frozen == m.size()) first_frozen = i;
      previous = c;
    }
    if (m[i].text == "WATCHDOG=1" && first_frozen == m.size()) ++pings_before_stall;
  }
  ASSERT_LT(first_frozen, m.size()) << "the loop never stalled:\n" << h.log();
  EXPECT_GE(status_cycles(m[first_frozen]), 1000);
  EXPECT_LE(status_cycles(m[first_frozen]), 1500);
  EXPECT_GE(pings_before_stall, 5u);
  for (std::size_t i = first_frozen; i < m.size(); ++i) {
    EXPECT_NE(m[i].text, "WATCHDOG=1") << "fed the watchdog at " << m[i].t_s << " s after the loop stalled";
  }
  // The supervisor stayed alive and kept reporting (STATUS) while starving the watchdog.
  std::size_t status_after = 0;
  for (std::size_t i = first_frozen; i < m.size(); ++i) status_after += status_cycles(m[i]) >= 0;
  EXPECT_GE(status_after, 5u);
  // READY came before the stall.
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].text == "READY=1") {
      EXPECT_LT(i, first_frozen);
    }
  }
}

TEST(SdNotify, SighupReloadsSafeSettingsBetweenReloadingAndReady) {
  NotifyHarness h("  ready_after_cycles: 50\n");
  h.start();
  h.collect(5.0, [](const Message& x) { return x.text == "READY=1"; });
  ASSERT_EQ(count(h.messages(), "READY=1"), 1u) << h.log();
  // Change the status interval and the log level on disk, then SIGHUP.
  {
    std::string yaml = read_all(h.config_path());
    yaml = replace_once(yaml, "  level: info\n", "  level: debug\n");
    std::ofstream(h.config_path()) << yaml;
  }
  kill(h.pid(), SIGHUP);
  h.collect(1.0);
  ASSERT_EQ(h.stop(), 0) << h.log();
  const auto& m = h.messages();
  std::size_t reloading = m.size();
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].text == "RELOADING=1") reloading = i;
  }
  ASSERT_LT(reloading, m.size()) << h.log();
  bool ready_after = false;
  for (std::size_t i = reloading + 1; i < m.size(); ++i) ready_after = ready_after || m[i].text == "READY=1";
  EXPECT_TRUE(ready_after);
  EXPECT_EQ(count(m, "RELOADING=1"), 1u);
  EXPECT_NE(h.log().find("reloaded log.level debug"), std::string::npos) << h.log();
  EXPECT_EQ(count(m, "STOPPING=1"), 1u);
}

// Where systemd must hear nothing, the socket it listens on is read, not just the exit code: a
// run outside systemd, a validation run and a start that fails. The same harness's service run
// above receives its READY=1, so a message sent here would be seen.
TEST(SdNotify, WithoutNotifySocketNothingIsSentAndTheRunIsClean) {
  NotifyHarness h("");
  h.start({"--config", h.config_path(), "--clock", "sim", "--duration", "0.5"}, /*advertise=*/false);
  EXPECT_EQ(h.wait_exit(30.0), 0) << h.log();
  EXPECT_TRUE(h.messages().empty()) << "sent without NOTIFY_SOCKET: " << h.messages().front().text;
  EXPECT_NE(h.log().find("summary"), std::string::npos) << h.log();
}

TEST(SdNotify, AValidationRunTellsTheManagerNothing) {
  // As an ExecStartPre=motiond --check-config would run, with the service's NOTIFY_SOCKET.
  NotifyHarness h("");
  h.start({"--check-config", h.config_path()});
  EXPECT_EQ(h.wait_exit(30.0), 0) << h.log();
  EXPECT_NE(h.log().find("valid"), std::string::npos) << h.log();
  EXPECT_TRUE(h.messages().empty()) << h.messages().front().text;
}

TEST(SdNotify, AStartThatFailsIsNeverReported) {
  // Rows 4 and 14 of docs/faults.md: a start-up that fails exits non-zero and systemd is never
  // told READY. Here the configuration is refused.
  NotifyHarness h("");
  const std::string bad = h.write_config("bad.yaml", "clock: real\nrt:\n  period_us: .nan\n");
  h.start({"--config", bad});
  EXPECT_EQ(h.wait_exit(30.0), 1) << h.log();
  EXPECT_NE(h.log().find("bad.yaml:3:"), std::string::npos) << h.log();
  for (const auto& m : h.messages()) EXPECT_NE(m.text, "READY=1");
  EXPECT_TRUE(h.messages().empty()) << h.messages().front().text;
}

}  // namespace
