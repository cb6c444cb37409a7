#pragma once
// motiond itself (the built binary, on its simulated bus and the real clock) with DDS on a
// domain of this test's own, over shared memory and loopback UDP only, and one client in this
// process: what a command means is the real daemon's answer, never a stand-in's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "config/loader.hpp"
#include "dds/motion_client.hpp"
#include "tests/support/dds_domain.hpp"
#include "tests/support/subprocess.hpp"

namespace motion::dds::testing {

inline constexpr rt::Nanos kDaemonStartTimeout = 20 * rt::kNanosPerSecond;
inline constexpr rt::Nanos kCommandReplyTimeout = 5 * rt::kNanosPerSecond;

/// Polls `condition` every 5 ms until it holds or `timeout` passes.
inline bool within(const std::function<bool()>& condition, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

inline CommandRequest request(CommandKind kind) {
  CommandRequest r;
  r.kind = static_cast<std::uint8_t>(kind);
  return r;
}

inline CommandRequest move_request(const std::string& axis, double target_rad) {
  CommandRequest r = request(CommandKind::kMove);
  r.axes = {axis};
  r.values = {target_rad};
  return r;
}

class RealMotiond : public ::testing::Test {
 protected:
  /// The embedded default (a 2-link arm, PID, 1 kHz) without its demonstration program, on this
  /// test's domain, with computed torque prepared beside PID; `edits` (from → to) on top.
  void start_daemon(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
    domain_ = motion::test::reserved_dds_domain();
    std::string yaml(config::embedded_default_yaml());
    replace(yaml, "domain_id: 0", "domain_id: " + std::to_string(domain_));
    replace(yaml, "program:\n  enabled: true", "program:\n  enabled: false");
    replace(yaml, "  stats_rate_hz: 1.0", "  stats_rate_hz: 10.0");
    replace(yaml, "    pid:\n      anti_windup",
            "    ctc:\n      gains:\n        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}\n"
            "        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}\n    pid:\n      anti_windup");
    for (const auto& [from, to] : edits) replace(yaml, from, to);
    const auto dir = std::filesystem::temp_directory_path();
    const std::string stem = "motiond_dds_" + std::to_string(getpid()) + "_" + std::to_string(++started_);
    config_path_ = (dir / (stem + ".yaml")).string();
    log_path_ = (dir / (stem + ".log")).string();
    std::ofstream(config_path_) << yaml << "\nrecorder:\n  directory: " << dir.string() << "\n";
    daemon_ = std::make_unique<test::BackgroundProcess>(MOTIOND_PATH, std::vector<std::string>{"--config", config_path_, "--clock", "real"},
                                                        log_path_);
  }

  /// A client on the daemon's domain; waits until it has found the daemon.
  MotionClient& connect(MotionClient::Options options = {}) {
    client_participant_ = std::make_unique<Participant>(participant(domain_, "client"));
    client_ = std::make_unique<MotionClient>(*client_participant_, std::move(options));
    EXPECT_TRUE(client_->wait_for_daemon(kDaemonStartTimeout)) << daemon_log();
    return *client_;
  }

  static ParticipantConfig participant(int domain, const std::string& name) {
    ParticipantConfig c;
    c.domain_id = domain;
    c.name = name;
    return c;
  }

  Reply send(CommandRequest r, MotionClient* via = nullptr) {
    auto reply = (via ? via : client_.get())->send(std::move(r), kCommandReplyTimeout);
    EXPECT_TRUE(reply.has_value()) << "no reply";
    return reply.value_or(Reply{});
  }
  void accept(CommandRequest r) {
    const Reply reply = send(std::move(r));
    ASSERT_TRUE(reply.accepted) << reply.message;
  }
  Reply refuse(CommandRequest r, RejectReason why) {
    const Reply reply = send(std::move(r));
    EXPECT_FALSE(reply.accepted);
    EXPECT_EQ(reply.reason, why) << reply.message;
    EXPECT_FALSE(reply.message.empty());
    return reply;
  }

  bool state_is(GroupState s, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    return within([&] {
      auto st = client_->latest_state();
      return st && st->group_state == s;
    }, timeout);
  }
  /// The latest cycle the client has seen (empty before any).
  CycleTelemetry latest_cycle() {
    auto st = client_->latest_state();
    return st && !st->cycles.empty() ? st->cycles.back() : CycleTelemetry{};
  }
  bool has_event(rt::EventCode code, std::uint64_t after_sequence = 0) {
    for (const auto& e : client_->events()) {
      if (e.code == code && e.sequence > after_sequence) return true;
    }
    return false;
  }
  std::uint64_t last_event_sequence() {
    const auto events = client_->events();
    return events.empty() ? 0 : events.back().sequence;
  }

  std::string daemon_log() const {
    std::ifstream in(log_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  void TearDown() override {
    client_.reset();
    client_participant_.reset();
    if (daemon_) {
      const int code = daemon_->terminate();
      EXPECT_EQ(code, 0) << (code == test::BackgroundProcess::kHung ? "motiond did not exit within 20 s of SIGTERM\n" : "")
                         << daemon_log();
      std::filesystem::remove(config_path_);
      if (!HasFailure()) std::filesystem::remove(log_path_);
    }
  }

  int domain_ = 0;
  std::unique_ptr<Participant> client_participant_;
  std::unique_ptr<MotionClient> client_;

 private:
  static void replace(std::string& text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  int started_ = 0;
  std::string config_path_, log_path_;
  std::unique_ptr<test::BackgroundProcess> daemon_;
};

}  // namespace motion::dds::testing
