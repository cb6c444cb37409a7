// motiond as an operator meets it on a service box: e-stop by SIGUSR1 and by input file, the
// flight-recorder dump named in the fault's log line, rt.enforce refusing an unready machine,
// the config hash at start, and --check-config listing every mistake as file:line:column.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "config/hash.hpp"
#include "config/loader.hpp"
#include "tests/support/text.hpp"

namespace {

namespace fs = std::filesystem;

using motion::test::read_all;
using motion::test::replace_once;

class Dir {
 public:
  Dir() {
    path_ = fs::temp_directory_path() / ("motiond_svc_" + std::to_string(getpid()) + "_" + std::to_string(n_++));
    fs::create_directories(path_);
  }
  ~Dir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static inline int n_ = 0;
  fs::path path_;
};

/// The default with SCHED_OTHER (tests need no RT rights) plus `edits`, written to `file`.
std::string write_config(const fs::path& file, const std::vector<std::pair<std::string, std::string>>& edits,
                         const std::string& append = "") {
  std::string yaml(motion::config::embedded_default_yaml());
  yaml = replace_once(yaml, "  priority: 80 ", "  priority: 0 ");
  for (const auto& [from, to] : edits) yaml = replace_once(yaml, from, to);
  yaml += append;
  std::ofstream(file) << yaml;
  return file.string();
}

struct Child {
  pid_t pid = -1;
  fs::path log;
};

Child spawn(const std::vector<std::string>& args, const fs::path& log) {
  Child c;
  c.log = log;
  c.pid = fork();
  if (c.pid == 0) {
    if (freopen(log.c_str(), "w", stdout) == nullptr || freopen(log.c_str(), "a", stderr) == nullptr) _exit(126);
    unsetenv("NOTIFY_SOCKET");
    std::vector<std::string> copy = args;
    std::vector<char*> argv{const_cast<char*>(MOTIOND_PATH)};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(MOTIOND_PATH, argv.data());
    _exit(127);
  }
  return c;
}

int wait_exit(const Child& c) {
  int status = 0;
  waitpid(c.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool wait_for_log(const Child& c, const std::string& text, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (read_all(c.log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// The dump file named by the e_stop fault line, checked to hold `cycles` cycles of 2 axes.
void expect_dump(const std::string& log, int cycles) {
  const auto line_at = log.find("fault e_stop: group arm ");
  ASSERT_NE(line_at, std::string::npos) << log;
  const std::string fault_line = log.substr(line_at, log.find('\n', line_at) - line_at);
  const auto rec = fault_line.find(" recorder ");
  ASSERT_NE(rec, std::string::npos) << fault_line;
  const std::string path = fault_line.substr(rec + 10, fault_line.find(' ', rec + 10) - (rec + 10));
  ASSERT_GT(path.size(), 4u);
  EXPECT_EQ(path.substr(path.size() - 4), ".csv");
  EXPECT_NE(log.find("flight recorder: wrote " + path), std::string::npos) << log;
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("cycle,t_k_ns,", 0), 0u);
  int rows = 0;
  std::uint64_t previous = 0;
  bool consecutive = true;
  std::getline(in, line);  // first row
  previous = std::stoull(line);
  rows = 1;
  while (std::getline(in, line)) {
    const std::uint64_t c = std::stoull(line);
    // Increasing; on the real clock an overrun may skip a period (k jumps, t_k stays on the grid).
    consecutive = consecutive && c >= previous;
    previous = c;
    ++rows;
  }
  EXPECT_EQ(rows, 2 * cycles);
  EXPECT_TRUE(consecutive);
}

TEST(ServiceCli, Sigusr1IsAnEStopThatLatchesAndDumpsTheFlightRecorder) {
  Dir d;
  const std::string cfg = write_config(d / "m.yaml", {}, "\nrecorder:\n  cycles: 300\n  directory: " + (d / "state").string() + "\n");
  Child c = spawn({"--config", cfg}, d / "log");
  ASSERT_TRUE(wait_for_log(c, "ready:", 10)) << read_all(c.log);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // fill the recorder past its size
  kill(c.pid, SIGUSR1);
  ASSERT_TRUE(wait_for_log(c, "flight recorder: wrote", 5)) << read_all(c.log);
  ASSERT_TRUE(wait_for_log(c, "group arm state stopping -> fault", 5)) << read_all(c.log);
  kill(c.pid, SIGTERM);
  EXPECT_EQ(wait_exit(c), 0);
  const std::string log = read_all(c.log);
  EXPECT_NE(log.find("e-stop: SIGUSR1"), std::string::npos);
  expect_dump(log, 300);
}

TEST(ServiceCli, EStopInputFileStopsTheGroup) {
  Dir d;
  const std::string cfg = write_config(d / "m.yaml", {},
                                       "\nrecorder:\n  cycles: 100\n  directory: " + (d / "state").string() +
                                           "\nestop:\n  input_file: " + (d / "estop").string() + "\n");
  Child c = spawn({"--config", cfg}, d / "log");
  ASSERT_TRUE(wait_for_log(c, "ready:", 10)) << read_all(c.log);
  EXPECT_EQ(read_all(c.log).find("e-stop"), std::string::npos);
  std::ofstream(d / "estop") << "1";
  ASSERT_TRUE(wait_for_log(c, "group arm state stopping -> fault", 5)) << read_all(c.log);
  kill(c.pid, SIGTERM);
  EXPECT_EQ(wait_exit(c), 0);
  const std::string log = read_all(c.log);
  EXPECT_NE(log.find("e-stop: input file present"), std::string::npos);
  expect_dump(log, 100);
}

TEST(ServiceCli, EnforceRefusesAnUnreadyMachineNamingEachMissingPieceAndItsFix) {
  Dir d;
  const std::string cfg = write_config(d / "m.yaml", {{"enforce: false", "enforce: true"}, {"  priority: 0 ", "  priority: 80 "}});
  Child c = spawn({"--config", cfg, "--clock", "sim", "--duration", "1"}, d / "log");
  const int rc = wait_exit(c);
  const std::string log = read_all(c.log);
  if (log.find("rt check:") != std::string::npos && log.find("(fix:") == std::string::npos) {
    GTEST_SKIP() << "this machine passes every RT check";
  }
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("rt.enforce is on and the machine is not ready for real time"), std::string::npos) << log;
  EXPECT_NE(log.find("fix:"), std::string::npos);
  EXPECT_EQ(log.find("motiond running"), std::string::npos) << "the loop must not start";
}

TEST(ServiceCli, ConfigHashIsLoggedAtStart) {
  Dir d;
  const std::string cfg = write_config(d / "m.yaml", {});
  Child c = spawn({"--config", cfg, "--clock", "sim", "--duration", "0.2"}, d / "log");
  ASSERT_EQ(wait_exit(c), 0);
  motion::config::Config loaded = motion::config::load_file(cfg);
  loaded.clock = motion::config::ClockKind::kSim;  // the command line's override is part of what runs
  const std::string expected = motion::config::config_hash(loaded);
  EXPECT_NE(read_all(c.log).find("config hash " + expected), std::string::npos) << read_all(c.log);
}

TEST(ServiceCli, CheckConfigListsEveryErrorAsFileLineColumn) {
  Dir d;
  // Three mistakes of different kinds: a torque limit above the drive's rating, a SYNC period
  // that is not the loop period, and a group naming an axis that does not exist.
  const std::string cfg =
      write_config(d / "bad.yaml", {{"    torque_limit_nm: 200.0\n", "    torque_limit_nm: 200.0\n    drive_rated_torque_nm: 150.0\n"},
                                    {"    substeps: 10 ", "    sync_period_us: 2000\n    substeps: 10 "},
                                    {"    axes: [shoulder, elbow]\n    law: pid", "    axes: [shoulder, elbwo]\n    law: pid"}});
  Child c = spawn({"--check-config", cfg}, d / "log");
  EXPECT_EQ(wait_exit(c), 1);
  const std::string out = read_all(c.log);
  const std::string yaml = read_all(cfg);
  // Each error's line:column is where the offending value is in the file.
  auto line_of = [&yaml](const std::string& needle) {
    const auto at = yaml.find(needle);
    return 1 + static_cast<int>(std::count(yaml.begin(), yaml.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  };
  // file:line:column: key: reason
  std::istringstream lines(out);
  std::string line;
  std::vector<std::pair<std::string, int>> found;  // key, line
  while (std::getline(lines, line)) {
    if (line.rfind(cfg + ":", 0) != 0) continue;
    std::istringstream rest(line.substr(cfg.size() + 1));
    int l = 0, col = 0;
    char c1 = 0, c2 = 0, space = 0;
    std::string key;
    rest >> l >> c1 >> col >> c2 >> std::noskipws >> space >> std::skipws >> key;
    ASSERT_TRUE(rest && c1 == ':' && c2 == ':' && space == ' ' && l > 0 && col > 0 && key.back() == ':') << line;
    key.pop_back();
    found.emplace_back(key, l);
  }
  ASSERT_EQ(found.size(), 3u) << out;
  EXPECT_EQ(found[0].first, "axes[0].torque_limit_nm");
  EXPECT_EQ(found[0].second, line_of("torque_limit_nm: 200.0"));
  EXPECT_EQ(found[1].first, "buses[0].sync_period_us");
  EXPECT_EQ(found[1].second, line_of("sync_period_us: 2000"));
  EXPECT_EQ(found[2].first, "groups[0].axes[1]");
  EXPECT_EQ(found[2].second, line_of("[shoulder, elbwo]"));
  EXPECT_NE(out.find("did you mean 'elbow'"), std::string::npos) << out;
  EXPECT_NE(out.find("3 error(s)"), std::string::npos);
}

}  // namespace
