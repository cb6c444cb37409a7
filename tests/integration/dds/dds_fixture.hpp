#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "dds/motion_client.hpp"
#include "fake_motiond.hpp"
#include "tests/support/dds_domain.hpp"

namespace motion::dds::testing {

inline constexpr rt::Nanos kDiscoveryTimeout = 10 * rt::kNanosPerSecond;
inline constexpr rt::Nanos kReplyTimeout = 5 * rt::kNanosPerSecond;

/// Polls `condition` every 5 ms until it holds or `timeout` passes.
inline bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

inline ParticipantConfig participant_config(int domain, const std::string& name) {
  ParticipantConfig c;
  c.domain_id = domain;
  c.name = name;
  return c;
}

inline CommandRequest command(CommandKind kind) {
  CommandRequest r;
  r.kind = static_cast<std::uint8_t>(kind);
  return r;
}

inline CommandRequest move_command(const std::string& axis, double target) {
  CommandRequest r = command(CommandKind::kMove);
  r.axes = {axis};
  r.values = {target};
  return r;
}

inline MotionClient::Options with_id(const std::string& id) {
  MotionClient::Options o;
  o.client_id = id;
  return o;
}

/// A fake motiond and one client on a domain of this process's own, over SHM + loopback UDP.
class DdsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    force_inter_process_delivery();
    domain_ = motion::test::reserved_dds_domain();
  }

  void start_daemon(TelemetryConfig telemetry = fast_stats()) {
    FakeMotiond::Options o;
    o.participant = participant_config(domain_, "motiond");
    o.telemetry = telemetry;
    daemon_ = std::make_unique<FakeMotiond>(o);
  }

  MotionClient& start_client(MotionClient::Options options = {}) {
    client_participant_ = std::make_unique<Participant>(participant_config(domain_, "client"));
    client_ = std::make_unique<MotionClient>(*client_participant_, std::move(options));
    return *client_;
  }

  static TelemetryConfig fast_stats() {
    TelemetryConfig t;
    t.stats_rate_hz = 10.0;
    return t;
  }

  /// Sends `r` and expects it accepted.
  void accept(CommandRequest r) {
    auto reply = client_->send(std::move(r), kReplyTimeout);
    ASSERT_TRUE(reply.has_value()) << "no reply";
    ASSERT_TRUE(reply->accepted) << reply->message;
  }

  bool state_is(GroupState s) {
    return eventually([&] {
      auto st = client_->latest_state();
      return st && st->group_state == s;
    });
  }

  void TearDown() override {
    client_.reset();
    client_participant_.reset();
    daemon_.reset();
  }

  int domain_ = 0;
  std::unique_ptr<FakeMotiond> daemon_;
  std::unique_ptr<Participant> client_participant_;
  std::unique_ptr<MotionClient> client_;
};

}  // namespace motion::dds::testing
