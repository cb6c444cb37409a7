// End to end over DDS (SHM + loopback UDP): discovery, status, move, record, rejection, events.

#include <algorithm>
#include <cmath>
#include <mutex>

#include "dds_fixture.hpp"

namespace motion::dds::testing {
namespace {

TEST_F(DdsTest, DaemonIsDiscoveredAndReportsItsAxes) {
  start_daemon();
  MotionClient& c = start_client();
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  auto stats = c.latest_stats();
  ASSERT_TRUE(stats);
  EXPECT_EQ(stats->axis_names, (std::vector<std::string>{"shoulder", "elbow"}));
  EXPECT_EQ(stats->period, rt::kNanosPerMilli);
  EXPECT_EQ(stats->dds_version, dds_version());
  EXPECT_GT(stats->cycles, 0u);
  EXPECT_EQ(stats->wake_latency.count, stats->cycles);  // the loop records one sample per cycle
  ASSERT_TRUE(eventually([&] { return c.latest_state().has_value(); }));
  auto state = c.latest_state();
  EXPECT_EQ(state->axis_names, stats->axis_names);
  EXPECT_EQ(state->group_state, GroupState::kDisabled);
  ASSERT_FALSE(state->cycles.empty());
  EXPECT_EQ(state->cycles.front().axis_count, 2);
}

TEST_F(DdsTest, NoDaemonMeansATimeoutNotAHang) {
  MotionClient& c = start_client();
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(c.wait_for_daemon(300 * rt::kNanosPerMilli));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(3));
  EXPECT_FALSE(c.send(command(CommandKind::kEnable), 200 * rt::kNanosPerMilli).has_value());
}

TEST_F(DdsTest, EnableAndMoveEndToEnd) {
  start_daemon();
  MotionClient& c = start_client();
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  accept(command(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  CommandRequest m = move_command("elbow", 0.4);
  m.velocity_limit_rad_s = 2.0;
  accept(m);
  ASSERT_TRUE(eventually([&] {
    auto st = c.latest_state();
    return st && st->group_state == GroupState::kEnabled && std::abs(st->cycles.back().axes[1].position_rad - 0.4) < 1e-6;
  }));
  EXPECT_NEAR(daemon_->position(1), 0.4, 1e-6);
  EXPECT_NEAR(daemon_->position(0), 0.0, 1e-12);  // the other axis stayed put
  auto events = c.events();
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const rt::Event& e) { return e.code == rt::EventCode::kMotionDone; }));
}

TEST_F(DdsTest, RejectedCommandReturnsItsReasonAndChangesNothing) {
  start_daemon();
  MotionClient& c = start_client();
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));

  // Wrong state first: a move while disabled.
  auto r = c.send(move_command("elbow", 0.1), kReplyTimeout);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->accepted);
  EXPECT_EQ(r->reason, RejectReason::kWrongState);

  accept(command(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  const std::uint64_t applied = daemon_->commands_applied();
  const double q0 = daemon_->position(1);

  struct Bad {
    CommandRequest request;
    RejectReason reason;
  };
  std::vector<Bad> bad{{move_command("elbow", 9.0), RejectReason::kOutOfLimits},
                       {move_command("elbow", std::nan("")), RejectReason::kNonFinite},
                       {move_command("wrist", 0.1), RejectReason::kUnknownAxis}};
  for (auto& b : bad) {
    auto reply = c.send(b.request, kReplyTimeout);
    ASSERT_TRUE(reply);
    EXPECT_FALSE(reply->accepted);
    EXPECT_EQ(reply->reason, b.reason) << reply->message;
    EXPECT_FALSE(reply->message.empty());
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(daemon_->commands_applied(), applied);
  EXPECT_EQ(daemon_->position(1), q0);
  EXPECT_EQ(daemon_->group_state(), GroupState::kEnabled);
  EXPECT_EQ(daemon_->command_counters().rejected, 4u);
}

TEST_F(DdsTest, ReplayedSequenceIsStale) {
  start_daemon();
  // Two clients with the same id stand in for a replayed (or duplicated) command stream.
  MotionClient& c = start_client(with_id("replayer"));
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  accept(command(CommandKind::kDisable));  // sequence 1
  Participant p2(participant_config(domain_, "replayer-2"));
  MotionClient c2(p2, with_id("replayer"));
  ASSERT_TRUE(c2.wait_for_daemon(kDiscoveryTimeout));
  auto r = c2.send(command(CommandKind::kDisable), kReplyTimeout);  // sequence 1 again
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->accepted);
  EXPECT_EQ(r->reason, RejectReason::kStaleSequence);
}

TEST_F(DdsTest, RecordingGetsEveryCycleOfEveryAxis) {
  start_daemon();
  std::mutex m;
  std::vector<CycleTelemetry> cycles;
  MotionClient::Options o;
  o.reliable_state = true;
  o.state_depth = 64;
  o.on_state = [&](const StateSample& s) {
    std::lock_guard<std::mutex> lock(m);
    cycles.insert(cycles.end(), s.cycles.begin(), s.cycles.end());
  };
  MotionClient& c = start_client(o);
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  accept(command(CommandKind::kEnable));
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(m);
    return cycles.size() >= 1000;
  }, std::chrono::seconds(10)));
  std::lock_guard<std::mutex> lock(m);
  for (std::size_t i = 1; i < cycles.size(); ++i) {
    ASSERT_EQ(cycles[i].cycle, cycles[i - 1].cycle + 1) << "gap after cycle " << cycles[i - 1].cycle;
    ASSERT_EQ(cycles[i].t_k - cycles[i - 1].t_k, rt::kNanosPerMilli);
    ASSERT_EQ(cycles[i].axis_count, 2);
  }
  EXPECT_EQ(daemon_->publisher_counters().state_write_drops, 0u);
}

TEST_F(DdsTest, DecimationAndBatchingFollowTheConfig) {
  TelemetryConfig t = fast_stats();
  t.state_decimation = 4;
  t.state_batch = 5;
  start_daemon(t);
  MotionClient::Options o;
  o.reliable_state = true;
  std::mutex m;
  std::vector<StateSample> batches;
  o.on_state = [&](const StateSample& s) {
    std::lock_guard<std::mutex> lock(m);
    batches.push_back(s);
  };
  MotionClient& c = start_client(o);
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(m);
    return batches.size() >= 10;
  }));
  std::lock_guard<std::mutex> lock(m);
  for (std::size_t b = 0; b < batches.size(); ++b) {
    ASSERT_EQ(batches[b].cycles.size(), 5u);
    for (std::size_t i = 1; i < 5; ++i) EXPECT_EQ(batches[b].cycles[i].cycle, batches[b].cycles[i - 1].cycle + 4);
    if (b > 0) {
      EXPECT_EQ(batches[b].batch_sequence, batches[b - 1].batch_sequence + 1);
    }
  }
}

TEST_F(DdsTest, EventsArriveInOrderWithoutGaps) {
  start_daemon();
  MotionClient& c = start_client();
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  for (int i = 0; i < 5; ++i) {
    accept(command(CommandKind::kEnable));
    ASSERT_TRUE(state_is(GroupState::kEnabled));
    accept(command(CommandKind::kDisable));
    ASSERT_TRUE(state_is(GroupState::kDisabled));
  }
  for (int i = 0; i < 50; ++i) daemon_->emit_warning();
  ASSERT_TRUE(eventually([&] { return c.events().size() == daemon_->events_emitted(); }));
  auto events = c.events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().sequence, 1u);
  for (std::size_t i = 1; i < events.size(); ++i) ASSERT_EQ(events[i].sequence, events[i - 1].sequence + 1);
  // enable → enabling → enabled → disabled, five times: 15 state changes before the warnings.
  std::size_t changes = std::count_if(events.begin(), events.end(), [](const rt::Event& e) { return e.code == rt::EventCode::kStateChange; });
  EXPECT_EQ(changes, 15u);
}

TEST_F(DdsTest, LateJoinerReceivesTheLastEvents) {
  TelemetryConfig t = fast_stats();
  t.event_history = 5;
  start_daemon(t);
  {
    // Without any reader, events still go into the writer's history.
    for (int i = 0; i < 12; ++i) daemon_->emit_warning();
    ASSERT_TRUE(eventually([&] { return daemon_->events_emitted() == 12; }));
  }
  MotionClient::Options o;
  o.event_history = 5;
  MotionClient& c = start_client(o);
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  ASSERT_TRUE(eventually([&] { return c.events().size() >= 5; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  auto events = c.events();
  ASSERT_EQ(events.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(events[i].sequence, 8u + i);  // the last five of 1..12
}

TEST_F(DdsTest, JogStopsAtItsDeadmanDeadline) {
  start_daemon();
  MotionClient& c = start_client();
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  accept(command(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  CommandRequest j = command(CommandKind::kJog);
  j.axes = {"shoulder"};
  j.values = {0.5};
  j.deadline_ns = 100 * rt::kNanosPerMilli;
  accept(j);
  ASSERT_TRUE(eventually([&] {
    auto ev = c.events();
    return std::any_of(ev.begin(), ev.end(), [](const rt::Event& e) { return e.code == rt::EventCode::kCommandDeadline; });
  }));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  const double q = daemon_->position(0);
  EXPECT_GT(q, 0.0);
  EXPECT_LT(q, 0.5 * 0.5);  // at most the deadline plus latency's worth of travel, far from unbounded
}

TEST_F(DdsTest, GainsAndLawReachTheDaemonAndItsStats) {
  start_daemon();
  MotionClient& c = start_client();
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  CommandRequest g = command(CommandKind::kSetGains);
  g.axes = {"shoulder"};
  g.gains = AxisGains{321.0, 2.0, 33.0, 0.5};
  accept(g);
  CommandRequest law = command(CommandKind::kSetLaw);
  law.law = "computed_torque";
  accept(law);
  ASSERT_TRUE(eventually([&] {
    auto s = c.latest_stats();
    return s && s->law == "computed_torque" && s->gains.size() == 2 && s->gains[0].kp == 321.0;
  }));
  EXPECT_EQ(daemon_->gains(0).kd, 33.0);
  EXPECT_EQ(daemon_->gains(1).kp, 100.0);
}

TEST_F(DdsTest, CommandFloodIsBoundedAndEveryCommandIsAccountedFor) {
  start_daemon();
  MotionClient& c = start_client();
  ASSERT_TRUE(c.wait_for_daemon(kDiscoveryTimeout));
  // A raw writer floods without waiting for replies; one client id, increasing sequences.
  Participant p(participant_config(domain_, "flooder"));
  MotionClient flooder(p, with_id("flooder"));
  ASSERT_TRUE(flooder.wait_for_daemon(kDiscoveryTimeout));
  constexpr std::uint64_t kFlood = 3000;
  // The first command makes the flooder known to the daemon; the last one, waited for, closes
  // the stream. Between them the reader's bounded history overwrites what it cannot keep up with.
  ASSERT_TRUE(flooder.send(command(CommandKind::kDisable), kReplyTimeout));
  for (std::uint64_t i = 0; i < kFlood; ++i) flooder.send(command(CommandKind::kDisable), 0);
  auto last = flooder.send(command(CommandKind::kDisable), kReplyTimeout);
  ASSERT_TRUE(last);
  // The RT command queue (16 here) may still be full from the flood: then "busy", never silence.
  EXPECT_TRUE(last->accepted || last->reason == RejectReason::kBusy) << last->message;
  auto cc = daemon_->command_counters();
  EXPECT_EQ(cc.received + cc.lost, kFlood + 2) << "every sequence number is received or counted lost";
  EXPECT_EQ(cc.accepted + cc.rejected, cc.received);
  // The daemon is still responsive to others once its queue has drained.
  EXPECT_TRUE(eventually([&] {
    auto r = c.send(command(CommandKind::kEnable), kReplyTimeout);
    return r && r->accepted;
  }));
}

}  // namespace
}  // namespace motion::dds::testing
