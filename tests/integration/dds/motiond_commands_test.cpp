// What motiond's commands mean over DDS, asked of motiond itself: state rules (set-law only
// while disabled, set-gains only for PID), rejections with their reasons and nothing changed,
// stale sequences, the jog deadman, event order and history, every cycle recorded, the
// configured decimation and batching, and a command flood accounted for.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "tests/integration/dds/motiond_fixture.hpp"

namespace motion::dds::testing {
namespace {

constexpr double kPeriodS = 1e-3;  // the embedded default's rt.period_us

TEST_F(RealMotiond, NoDaemonMeansATimeoutNotAHang) {
  Participant p(participant(motion::test::reserved_dds_domain(), "alone"));
  MotionClient c(p, MotionClient::Options{});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(c.wait_for_daemon(300 * rt::kNanosPerMilli));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(3));
  EXPECT_FALSE(c.send(request(CommandKind::kEnable), 200 * rt::kNanosPerMilli).has_value());
}

TEST_F(RealMotiond, IsDiscoveredAndReportsItsConfiguredAxes) {
  start_daemon();
  MotionClient& c = connect();
  auto stats = c.latest_stats();
  ASSERT_TRUE(stats);
  EXPECT_EQ(stats->axis_names, (std::vector<std::string>{"shoulder", "elbow"}));
  EXPECT_EQ(stats->period, rt::kNanosPerMilli);
  EXPECT_EQ(stats->dds_version, dds_version());
  EXPECT_EQ(stats->law, "pid");
  ASSERT_TRUE(within([&] { return c.latest_state().has_value(); }));
  auto state = c.latest_state();
  EXPECT_EQ(state->axis_names, stats->axis_names);
  EXPECT_EQ(state->group_state, GroupState::kDisabled);
  ASSERT_FALSE(state->cycles.empty());
  EXPECT_EQ(state->cycles.front().axis_count, 2);
}

TEST_F(RealMotiond, EnableAndMoveReachTheTargetOnTheSimulatedArm) {
  start_daemon();
  connect();
  accept(request(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  CommandRequest m = move_request("elbow", 0.4);
  m.velocity_limit_rad_s = 2.0;
  accept(m);
  ASSERT_TRUE(within([&] { return has_event(rt::EventCode::kMotionDone); }, std::chrono::seconds(10)));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  const CycleTelemetry at = latest_cycle();
  EXPECT_NEAR(at.axes[1].reference_rad, 0.4, 1e-9);
  EXPECT_NEAR(at.axes[1].position_rad, 0.4, 0.01);  // the plant's arm, tracked by PID
  EXPECT_NEAR(at.axes[0].reference_rad, 0.0, 1e-12) << "the other axis stayed put";
}

TEST_F(RealMotiond, RejectedCommandsCarryTheirReasonAndChangeNothing) {
  start_daemon();
  MotionClient& c = connect();
  refuse(move_request("elbow", 0.1), RejectReason::kWrongState);  // disabled: enable first
  accept(request(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  const double before = latest_cycle().axes[1].reference_rad;
  refuse(move_request("elbow", 9.0), RejectReason::kOutOfLimits);
  refuse(move_request("elbow", std::nan("")), RejectReason::kNonFinite);
  refuse(move_request("wrist", 0.1), RejectReason::kUnknownAxis);
  CommandRequest fast = move_request("elbow", 0.1);
  fast.velocity_limit_rad_s = 30.0;  // the axis allows 3 rad/s
  refuse(fast, RejectReason::kOutOfLimits);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(latest_cycle().axes[1].reference_rad, before);
  EXPECT_EQ(c.latest_state()->group_state, GroupState::kEnabled);
  EXPECT_TRUE(within([&] {
    auto s = c.latest_stats();
    return s && s->commands_rejected == 5 && s->commands_received == 6;
  })) << "the daemon counts what it refused";
}

TEST_F(RealMotiond, SetLawOnlyWhileDisabled) {
  start_daemon();
  MotionClient& c = connect();
  accept(request(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  CommandRequest to_ctc = request(CommandKind::kSetLaw);
  to_ctc.law = "ctc";
  const Reply enabled = refuse(to_ctc, RejectReason::kWrongState);
  EXPECT_NE(enabled.message.find("disabled"), std::string::npos) << enabled.message;
  accept(request(CommandKind::kDisable));
  ASSERT_TRUE(state_is(GroupState::kDisabled));
  CommandRequest magic = request(CommandKind::kSetLaw);
  magic.law = "magic";
  refuse(magic, RejectReason::kMalformed);
  EXPECT_EQ(c.latest_stats()->law, "pid");
  accept(to_ctc);
  EXPECT_TRUE(within([&] { return c.latest_stats()->law == "ctc"; }));
  // And the arm moves under computed torque.
  accept(request(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  accept(move_request("shoulder", 0.3));
  ASSERT_TRUE(within([&] { return has_event(rt::EventCode::kMotionDone); }, std::chrono::seconds(10)));
  EXPECT_NEAR(latest_cycle().axes[0].position_rad, 0.3, 0.01);
}

TEST_F(RealMotiond, GainsAreTakenByPidAndRefusedUnderAnotherLaw) {
  start_daemon();
  MotionClient& c = connect();
  CommandRequest gains = request(CommandKind::kSetGains);
  gains.axes = {"elbow"};
  gains.gains = AxisGains{200.0, 2000.0, 7.0, 0.0};
  accept(gains);
  const std::uint64_t seen = last_event_sequence();
  // The cycle took them: no late refusal follows the reply (the events stream is reliable).
  accept(request(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  EXPECT_FALSE(has_event(rt::EventCode::kCommandRejected, seen));
  accept(request(CommandKind::kDisable));
  ASSERT_TRUE(state_is(GroupState::kDisabled));
  CommandRequest to_ctc = request(CommandKind::kSetLaw);
  to_ctc.law = "ctc";
  accept(to_ctc);
  ASSERT_TRUE(within([&] { return c.latest_stats()->law == "ctc"; }));
  // Computed torque has no PID gains: refused with the reason, not "accepted" and then dropped.
  const Reply r = refuse(gains, RejectReason::kWrongState);
  EXPECT_NE(r.message.find("ctc"), std::string::npos) << r.message;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(has_event(rt::EventCode::kCommandRejected, seen));
}

TEST_F(RealMotiond, AReplayedSequenceIsStale) {
  start_daemon();
  MotionClient::Options id;
  id.client_id = "replayer";
  connect(id);
  accept(request(CommandKind::kDisable));  // sequence 1
  // A second client with the same id stands in for a replayed (or duplicated) command stream.
  Participant p2(participant(domain_, "replayer-2"));
  MotionClient c2(p2, id);
  ASSERT_TRUE(c2.wait_for_daemon(kDaemonStartTimeout));
  const Reply r = send(request(CommandKind::kDisable), &c2);  // sequence 1 again
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.reason, RejectReason::kStaleSequence) << r.message;
}

TEST_F(RealMotiond, AJogStopsAtItsDeadmanDeadline) {
  start_daemon();
  connect();
  accept(request(CommandKind::kEnable));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  constexpr double kVelocity = 0.5, kDeadlineS = 0.1;
  CommandRequest j = request(CommandKind::kJog);
  j.axes = {"shoulder"};
  j.values = {kVelocity};
  j.deadline_ns = static_cast<rt::Nanos>(kDeadlineS * 1e9);
  accept(j);
  ASSERT_TRUE(within([&] { return has_event(rt::EventCode::kCommandDeadline); }));
  ASSERT_TRUE(state_is(GroupState::kEnabled));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the ramp down is over
  // Up at a ≤ 10 rad/s² to v, on until the deadline, down at a again: the ramps' areas cancel,
  // so the reference travels v·T_deadline, to within a cycle's step at each end.
  const double travel = latest_cycle().axes[0].reference_rad;
  EXPECT_NEAR(travel, kVelocity * kDeadlineS, 2.0 * kVelocity * kPeriodS);
}

// One enable and one disable: disabled → enabling → enabled → stopping (the ramp to rest) →
// disabled. Event values are the daemon's group states (value = new, limit = old).
constexpr double kDisabled = 0, kEnabling = 1, kEnabled = 2, kStopping = 3;
constexpr std::pair<double, double> kRound[] = {{kDisabled, kEnabling}, {kEnabling, kEnabled}, {kEnabled, kStopping}, {kStopping, kDisabled}};

std::size_t state_changes_after(const std::vector<rt::Event>& events, std::uint64_t sequence) {
  return static_cast<std::size_t>(std::count_if(events.begin(), events.end(), [sequence](const rt::Event& e) {
    return e.sequence > sequence && e.code == rt::EventCode::kStateChange;
  }));
}

TEST_F(RealMotiond, EventsArriveInOrderWithoutGaps) {
  start_daemon();
  MotionClient& c = connect();
  const std::uint64_t before = last_event_sequence();
  constexpr std::size_t kRounds = 5;
  for (std::size_t i = 0; i < kRounds; ++i) {
    accept(request(CommandKind::kEnable));
    ASSERT_TRUE(state_is(GroupState::kEnabled));
    accept(request(CommandKind::kDisable));
    ASSERT_TRUE(state_is(GroupState::kDisabled));
  }
  ASSERT_TRUE(within([&] { return state_changes_after(c.events(), before) >= kRounds * std::size(kRound); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto events = c.events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().sequence, 1u) << "the first event of the run (transient-local)";
  for (std::size_t i = 1; i < events.size(); ++i) ASSERT_EQ(events[i].sequence, events[i - 1].sequence + 1);
  // Exactly the rounds' state changes, in their order, and nothing else but the loop's own
  // overrun warnings (on a loaded machine a loop on the real clock without SCHED_FIFO overruns).
  std::vector<std::pair<double, double>> seen;
  for (const auto& e : events) {
    if (e.sequence <= before || e.code == rt::EventCode::kOverrun) continue;
    EXPECT_EQ(e.code, rt::EventCode::kStateChange) << "event " << e.sequence;
    if (e.code == rt::EventCode::kStateChange) seen.emplace_back(e.limit, e.value);
  }
  ASSERT_EQ(seen.size(), kRounds * std::size(kRound));
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], kRound[i % std::size(kRound)]) << "change " << i;
}

TEST_F(RealMotiond, ALateJoinerGetsTheEventsFromBeforeIt) {
  start_daemon();
  MotionClient& c = connect();
  for (int i = 0; i < 2; ++i) {
    accept(request(CommandKind::kEnable));
    ASSERT_TRUE(state_is(GroupState::kEnabled));
    accept(request(CommandKind::kDisable));
    ASSERT_TRUE(state_is(GroupState::kDisabled));
  }
  ASSERT_TRUE(within([&] { return state_changes_after(c.events(), 0) >= 2 * std::size(kRound); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto early = c.events();
  Participant p2(participant(domain_, "late"));
  MotionClient late(p2, MotionClient::Options{});
  ASSERT_TRUE(late.wait_for_daemon(kDaemonStartTimeout));
  // The late client gets the history (the last 100 events, transient-local) and then what is
  // new: the loop's overrun warnings may go on while it joins, nothing else happens.
  ASSERT_TRUE(within([&] {
    const auto got = late.events();
    return !got.empty() && got.back().sequence >= early.back().sequence;
  }));
  const auto got = late.events();
  for (std::size_t i = 1; i < early.size(); ++i) ASSERT_EQ(early[i].sequence, early[i - 1].sequence + 1) << "gap-free";
  for (std::size_t i = 1; i < got.size(); ++i) ASSERT_EQ(got[i].sequence, got[i - 1].sequence + 1) << "gap-free";
  constexpr std::uint64_t kHistory = 100;  // motiond's events writer keeps this many
  if (got.back().sequence - early.front().sequence < kHistory) {
    EXPECT_EQ(got.front().sequence, early.front().sequence) << "the whole history, from the first event of the run";
  }
  // What both saw is the same events; every early one still in the history reached the late one.
  std::size_t compared = 0, expected = 0;
  for (const auto& x : early) expected += x.sequence >= got.front().sequence;
  for (const auto& e : got) {
    if (e.sequence < early.front().sequence || e.sequence > early.back().sequence) continue;
    const rt::Event& x = early[static_cast<std::size_t>(e.sequence - early.front().sequence)];
    EXPECT_EQ(e.code, x.code) << e.sequence;
    EXPECT_EQ(e.cycle, x.cycle) << e.sequence;
    ++compared;
  }
  EXPECT_EQ(compared, expected);
  EXPECT_GT(compared, 0u);
}

TEST_F(RealMotiond, RecordingGetsEveryCycleTheLoopRanOrCountsItsLoss) {
  start_daemon();
  // The client lives until TearDown and its listener runs until then: what it fills is shared
  // with it, never a local of this body that a listener could write after the body has ended.
  struct Recorded {
    std::mutex m;
    std::vector<CycleTelemetry> cycles;
    std::vector<std::uint64_t> batches;
  };
  const auto recorded = std::make_shared<Recorded>();
  std::mutex& m = recorded->m;
  std::vector<CycleTelemetry>& cycles = recorded->cycles;
  std::vector<std::uint64_t>& batches = recorded->batches;
  MotionClient::Options o;
  o.reliable_state = true;
  o.state_depth = 64;
  o.on_state = [recorded](const StateSample& s) {
    std::lock_guard<std::mutex> lock(recorded->m);
    recorded->cycles.insert(recorded->cycles.end(), s.cycles.begin(), s.cycles.end());
    recorded->batches.push_back(s.batch_sequence);
  };
  MotionClient& c = connect(o);
  accept(request(CommandKind::kEnable));
  ASSERT_TRUE(within([&] {
    std::lock_guard<std::mutex> lock(m);
    return cycles.size() >= 2000;
  }, std::chrono::seconds(15)));
  // A stats report that covers the window (its loop figures are copied every 1000 cycles).
  std::uint64_t last = 0;
  {
    std::lock_guard<std::mutex> lock(m);
    last = cycles.back().cycle;
  }
  ASSERT_TRUE(within([&] {
    const auto s = c.latest_stats();
    return s && s->cycles + s->skipped_cycles > last;
  }));
  const auto stats = c.latest_stats();
  std::lock_guard<std::mutex> lock(m);
  std::uint64_t gaps = 0, lost_batches = 0;
  for (std::size_t i = 1; i < cycles.size(); ++i) {
    ASSERT_GT(cycles[i].cycle, cycles[i - 1].cycle) << "in cycle order";
    ASSERT_EQ(cycles[i].t_k - cycles[i - 1].t_k, static_cast<rt::Nanos>(cycles[i].cycle - cycles[i - 1].cycle) * rt::kNanosPerMilli)
        << "on the grid";
    ASSERT_EQ(cycles[i].axis_count, 2);
    gaps += cycles[i].cycle - cycles[i - 1].cycle - 1;
  }
  for (std::size_t i = 1; i < batches.size(); ++i) lost_batches += batches[i] - batches[i - 1] - 1;
  EXPECT_LE(lost_batches, stats->state_write_drops) << "every batch missing here was counted as dropped";
  constexpr std::uint64_t kBatch = 10;  // dds.state_batch of the embedded default
  EXPECT_LE(gaps, stats->skipped_cycles + kBatch * lost_batches) << "every missing cycle is accounted for";
  std::printf("[ figure ] recorded %zu cycles: %llu missing, %llu skipped by the loop, %llu batches not written\n", cycles.size(),
              static_cast<unsigned long long>(gaps), static_cast<unsigned long long>(stats->skipped_cycles),
              static_cast<unsigned long long>(lost_batches));
}

TEST_F(RealMotiond, DecimationAndBatchingFollowTheConfig) {
  start_daemon({{"state_decimation: 1", "state_decimation: 4"}, {"state_batch: 10", "state_batch: 5"}});
  struct Recorded {  // shared with the listener, which outlives this body (see above)
    std::mutex m;
    std::vector<StateSample> batches;
  };
  const auto recorded = std::make_shared<Recorded>();
  std::mutex& m = recorded->m;
  std::vector<StateSample>& batches = recorded->batches;
  MotionClient::Options o;
  o.reliable_state = true;
  o.on_state = [recorded](const StateSample& s) {
    std::lock_guard<std::mutex> lock(recorded->m);
    recorded->batches.push_back(s);
  };
  MotionClient& c = connect(o);
  ASSERT_TRUE(within([&] {
    std::lock_guard<std::mutex> lock(m);
    return batches.size() >= 50;
  }, std::chrono::seconds(10)));
  std::uint64_t last = 0;
  {
    std::lock_guard<std::mutex> lock(m);
    last = batches.back().cycles.back().cycle;
  }
  ASSERT_TRUE(within([&] {
    const auto s = c.latest_stats();
    return s && s->cycles + s->skipped_cycles > last;
  }));
  const auto stats = c.latest_stats();
  std::lock_guard<std::mutex> lock(m);
  std::uint64_t beyond = 0, lost_batches = 0;
  for (std::size_t b = 0; b < batches.size(); ++b) {
    ASSERT_EQ(batches[b].cycles.size(), 5u);
    for (std::size_t i = 1; i < 5; ++i) {
      const std::uint64_t step = batches[b].cycles[i].cycle - batches[b].cycles[i - 1].cycle;
      ASSERT_GE(step, 4u);
      beyond += step - 4;  // only periods the loop skipped
    }
    if (b > 0) {
      ASSERT_GT(batches[b].batch_sequence, batches[b - 1].batch_sequence);
      lost_batches += batches[b].batch_sequence - batches[b - 1].batch_sequence - 1;
    }
  }
  EXPECT_LE(beyond, stats->skipped_cycles);
  EXPECT_LE(lost_batches, stats->state_write_drops) << "a jump in the batch sequence is a counted drop";
}

TEST_F(RealMotiond, ACommandFloodIsBoundedAndEveryCommandIsAccountedFor) {
  start_daemon();
  MotionClient& c = connect();
  // A raw writer floods without waiting for replies; one client id, increasing sequences.
  Participant p(participant(domain_, "flooder"));
  MotionClient::Options id;
  id.client_id = "flooder";
  MotionClient flooder(p, id);
  ASSERT_TRUE(flooder.wait_for_daemon(kDaemonStartTimeout));
  constexpr std::uint64_t kFlood = 3000;
  // The first command makes the flooder known; the last one, waited for, closes the stream.
  // Between them the reader's bounded history overwrites what it cannot keep up with.
  ASSERT_TRUE(flooder.send(request(CommandKind::kDisable), kCommandReplyTimeout));
  for (std::uint64_t i = 0; i < kFlood; ++i) flooder.send(request(CommandKind::kDisable), 0);
  auto last = flooder.send(request(CommandKind::kDisable), kCommandReplyTimeout);
  ASSERT_TRUE(last);
  // The RT command ring may still be full from the flood: then "busy", never silence.
  EXPECT_TRUE(last->accepted || last->reason == RejectReason::kBusy) << last->message;
  EXPECT_TRUE(within([&] {
    auto s = c.latest_stats();
    return s && s->commands_received + s->commands_lost == kFlood + 2;
  })) << "every sequence number is received or counted lost";
  // The daemon still answers others once its ring has drained.
  EXPECT_TRUE(within([&] {
    auto r = c.send(request(CommandKind::kEnable), kCommandReplyTimeout);
    return r && r->accepted;
  }, std::chrono::seconds(10)));
  EXPECT_TRUE(state_is(GroupState::kEnabled));
}

}  // namespace
}  // namespace motion::dds::testing
