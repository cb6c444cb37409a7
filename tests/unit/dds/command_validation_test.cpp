#include "dds/command_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace motion::dds {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ValidationContext context(GroupState state = GroupState::kEnabled) {
  ValidationContext c;
  c.axes = {AxisLimits{"shoulder", -2.0, 2.0, 3.0, 10.0, 100.0}, AxisLimits{"elbow", -1.0, 1.5, 4.0, 12.0, 90.0}};
  c.state = state;
  c.laws = {"pid", "computed_torque"};
  return c;
}

CommandRequest request(CommandKind kind) {
  CommandRequest r;
  r.client_id = "test";
  r.request_id = 7;
  r.sequence = 1;
  r.kind = static_cast<std::uint8_t>(kind);
  return r;
}

CommandRequest move(std::vector<std::string> axes, std::vector<double> targets) {
  CommandRequest r = request(CommandKind::kMove);
  r.axes = std::move(axes);
  r.values = std::move(targets);
  return r;
}

CommandRequest trajectory(std::vector<WaypointRequest> waypoints) {
  CommandRequest r = request(CommandKind::kTrajectory);
  r.axes = {"shoulder", "elbow"};
  r.waypoints = std::move(waypoints);
  return r;
}

CommandRequest jog(double velocity, rt::Nanos deadline) {
  CommandRequest r = request(CommandKind::kJog);
  r.axes = {"elbow"};
  r.values = {velocity};
  r.deadline_ns = deadline;
  return r;
}

RejectReason reason(const CommandRequest& r, const ValidationContext& c = context()) { return validate_command(r, c).reason; }

TEST(CommandValidation, AcceptedMoveResolvesNamesAndIndicesToGroupOrder) {
  CommandRequest r = move({"elbow", "0"}, {1.0, -1.5});
  r.velocity_limit_rad_s = 2.0;
  r.trajectory_type = static_cast<std::uint8_t>(TrajectoryType::kJerkLimited);
  Verdict v = validate_command(r, context());
  ASSERT_TRUE(v.accepted()) << v.message;
  EXPECT_EQ(v.command.request_id, 7u);
  EXPECT_EQ(v.command.kind, CommandKind::kMove);
  ASSERT_EQ(v.command.axis_count, 2);
  EXPECT_EQ(v.command.axes[0], 1);  // elbow
  EXPECT_EQ(v.command.axes[1], 0);  // index 0 = shoulder
  EXPECT_EQ(v.command.values[0], 1.0);
  EXPECT_EQ(v.command.values[1], -1.5);
  EXPECT_EQ(v.command.velocity_limit_rad_s, 2.0);
  EXPECT_EQ(v.command.trajectory, TrajectoryType::kJerkLimited);
}

TEST(CommandValidation, PositionLimitsAreInclusive) {
  EXPECT_EQ(reason(move({"elbow"}, {1.5})), RejectReason::kNone);
  EXPECT_EQ(reason(move({"elbow"}, {-1.0})), RejectReason::kNone);
  EXPECT_EQ(reason(move({"elbow"}, {std::nextafter(1.5, 2.0)})), RejectReason::kOutOfLimits);
  EXPECT_EQ(reason(move({"elbow"}, {std::nextafter(-1.0, -2.0)})), RejectReason::kOutOfLimits);
}

TEST(CommandValidation, NonFiniteValuesAreRejectedInEveryNumericField) {
  EXPECT_EQ(reason(move({"shoulder"}, {kNaN})), RejectReason::kNonFinite);
  EXPECT_EQ(reason(move({"shoulder"}, {-kInf})), RejectReason::kNonFinite);
  for (double CommandRequest::*field : {&CommandRequest::velocity_limit_rad_s, &CommandRequest::acceleration_limit_rad_s2,
                                        &CommandRequest::jerk_limit_rad_s3}) {
    CommandRequest r = move({"shoulder"}, {0.5});
    r.*field = kNaN;
    EXPECT_EQ(reason(r), RejectReason::kNonFinite);
    r.*field = kInf;
    EXPECT_EQ(reason(r), RejectReason::kNonFinite);
  }
  EXPECT_EQ(reason(jog(kNaN, 100'000'000)), RejectReason::kNonFinite);
  EXPECT_EQ(reason(trajectory({{kNaN, {0.0, 0.0}}})), RejectReason::kNonFinite);
  EXPECT_EQ(reason(trajectory({{1.0, {0.0, kInf}}})), RejectReason::kNonFinite);
  for (double AxisGains::*gain : {&AxisGains::kp, &AxisGains::ki, &AxisGains::kd, &AxisGains::kaw}) {
    CommandRequest r = request(CommandKind::kSetGains);
    r.axes = {"shoulder"};
    r.gains.*gain = kNaN;
    EXPECT_EQ(reason(r), RejectReason::kNonFinite);
  }
}

TEST(CommandValidation, MotionBoundsMustNotExceedTheTightestListedAxis) {
  // shoulder allows 3 rad/s, elbow 4: a move of both may ask for 3, not for 3.5.
  CommandRequest r = move({"shoulder", "elbow"}, {0.0, 0.0});
  r.velocity_limit_rad_s = 3.0;
  EXPECT_EQ(reason(r), RejectReason::kNone);
  r.velocity_limit_rad_s = 3.5;
  EXPECT_EQ(reason(r), RejectReason::kOutOfLimits);
  r = move({"elbow"}, {0.0});
  r.velocity_limit_rad_s = 3.5;
  EXPECT_EQ(reason(r), RejectReason::kNone);
  r.acceleration_limit_rad_s2 = 12.5;
  EXPECT_EQ(reason(r), RejectReason::kOutOfLimits);
  r.acceleration_limit_rad_s2 = 0.0;
  r.jerk_limit_rad_s3 = 91.0;
  EXPECT_EQ(reason(r), RejectReason::kOutOfLimits);
  r.jerk_limit_rad_s3 = -1.0;
  EXPECT_EQ(reason(r), RejectReason::kOutOfLimits);
}

TEST(CommandValidation, UnknownAxesByNameOrIndex) {
  EXPECT_EQ(reason(move({"wrist"}, {0.0})), RejectReason::kUnknownAxis);
  EXPECT_EQ(reason(move({"2"}, {0.0})), RejectReason::kUnknownAxis);  // two axes: 0 and 1
  EXPECT_EQ(reason(move({"1"}, {0.0})), RejectReason::kNone);
  EXPECT_EQ(reason(move({"-1"}, {0.0})), RejectReason::kUnknownAxis);
  EXPECT_EQ(reason(move({"1x"}, {0.0})), RejectReason::kUnknownAxis);
  EXPECT_EQ(reason(move({""}, {0.0})), RejectReason::kUnknownAxis);
  CommandRequest gains = request(CommandKind::kSetGains);
  gains.axes = {"Shoulder"};  // names are case-sensitive
  EXPECT_EQ(reason(gains), RejectReason::kUnknownAxis);
}

TEST(CommandValidation, StateRules) {
  struct Case {
    CommandKind kind;
    GroupState state;
    bool accepted;
  };
  const Case cases[] = {
      {CommandKind::kEnable, GroupState::kDisabled, true},   {CommandKind::kEnable, GroupState::kFault, false},
      {CommandKind::kEnable, GroupState::kStopping, false},  {CommandKind::kEnable, GroupState::kEnabled, true},
      {CommandKind::kDisable, GroupState::kFault, true},     {CommandKind::kDisable, GroupState::kMoving, true},
      {CommandKind::kQuickStop, GroupState::kMoving, true},  {CommandKind::kQuickStop, GroupState::kDisabled, true},
      {CommandKind::kFaultReset, GroupState::kFault, true},  {CommandKind::kFaultReset, GroupState::kDisabled, false},
      {CommandKind::kSetLaw, GroupState::kDisabled, true},   {CommandKind::kSetLaw, GroupState::kEnabled, false},
      {CommandKind::kSetLaw, GroupState::kFault, false},     {CommandKind::kSetGains, GroupState::kMoving, true},
  };
  for (const Case& c : cases) {
    CommandRequest r = request(c.kind);
    if (c.kind == CommandKind::kSetLaw) r.law = "pid";
    if (c.kind == CommandKind::kSetGains) r.axes = {"elbow"};
    const Verdict v = validate_command(r, context(c.state));
    EXPECT_EQ(v.accepted(), c.accepted) << command_kind_name(c.kind) << " in " << group_state_name(c.state) << ": " << v.message;
    if (!c.accepted) {
      EXPECT_EQ(v.reason, RejectReason::kWrongState);
    }
  }
  for (GroupState s : {GroupState::kDisabled, GroupState::kEnabling, GroupState::kStopping, GroupState::kFault}) {
    EXPECT_EQ(reason(move({"elbow"}, {0.0}), context(s)), RejectReason::kWrongState) << group_state_name(s);
    EXPECT_EQ(reason(jog(0.1, 100'000'000), context(s)), RejectReason::kWrongState);
    EXPECT_EQ(reason(trajectory({{1.0, {0.0, 0.0}}}), context(s)), RejectReason::kWrongState);
  }
  EXPECT_EQ(reason(move({"elbow"}, {0.0}), context(GroupState::kMoving)), RejectReason::kNone);
}

TEST(CommandValidation, StateIsCheckedBeforeValues) {
  // A move that is wrong in every way while faulted is refused for the state first.
  EXPECT_EQ(reason(move({"wrist"}, {kNaN}), context(GroupState::kFault)), RejectReason::kWrongState);
}

TEST(CommandValidation, MalformedRequests) {
  EXPECT_EQ(reason(request(static_cast<CommandKind>(0))), RejectReason::kMalformed);
  CommandRequest unknown = request(CommandKind::kEnable);
  unknown.kind = 200;
  EXPECT_EQ(reason(unknown), RejectReason::kMalformed);
  EXPECT_EQ(reason(move({}, {})), RejectReason::kMalformed);
  EXPECT_EQ(reason(move({"elbow"}, {0.0, 1.0})), RejectReason::kMalformed);
  EXPECT_EQ(reason(move({"elbow", "elbow"}, {0.0, 0.0})), RejectReason::kMalformed);
  EXPECT_EQ(reason(move({"elbow", "1"}, {0.0, 0.0})), RejectReason::kMalformed);  // same axis twice
  CommandRequest bad_type = move({"elbow"}, {0.0});
  bad_type.trajectory_type = kTrajectoryTypeCount;
  EXPECT_EQ(reason(bad_type), RejectReason::kMalformed);
  CommandRequest law = request(CommandKind::kSetLaw);
  law.law = "sliding_mode";
  EXPECT_EQ(reason(law, context(GroupState::kDisabled)), RejectReason::kMalformed);
  law.law = "computed_torque";
  Verdict ok = validate_command(law, context(GroupState::kDisabled));
  ASSERT_TRUE(ok.accepted());
  EXPECT_STREQ(ok.command.law.data(), "computed_torque");
}

TEST(CommandValidation, Trajectories) {
  Verdict ok = validate_command(trajectory({{0.5, {0.1, 0.2}}, {1.0, {0.5, -0.2}}}), context());
  ASSERT_TRUE(ok.accepted()) << ok.message;
  EXPECT_EQ(ok.command.waypoint_count, 2);
  EXPECT_EQ(ok.command.waypoints[1].time_s, 1.0);
  EXPECT_EQ(ok.command.waypoints[1].positions_rad[1], -0.2);

  EXPECT_EQ(reason(trajectory({})), RejectReason::kMalformed);
  EXPECT_EQ(reason(trajectory({{1.0, {0.0}}})), RejectReason::kMalformed);                      // one position, two axes
  EXPECT_EQ(reason(trajectory({{1.0, {0.0, 0.0}}, {1.0, {0.1, 0.1}}})), RejectReason::kMalformed);  // times not increasing
  EXPECT_EQ(reason(trajectory({{0.0, {0.0, 0.0}}})), RejectReason::kMalformed);                 // time 0 is "now"
  EXPECT_EQ(reason(trajectory({{1.0, {0.0, 1.6}}})), RejectReason::kOutOfLimits);
  // shoulder allows 3 rad/s: 1.6 rad in 0.5 s needs 3.2 rad/s on average.
  EXPECT_EQ(reason(trajectory({{1.0, {-0.8, 0.0}}, {1.5, {0.8, 0.0}}})), RejectReason::kOutOfLimits);
  EXPECT_EQ(reason(trajectory({{1.0, {-0.7, 0.0}}, {1.5, {0.8, 0.0}}})), RejectReason::kNone);
  std::vector<WaypointRequest> many;
  for (std::size_t i = 0; i <= kMaxWaypoints; ++i) many.push_back({0.1 * static_cast<double>(i + 1), {0.0, 0.0}});
  EXPECT_EQ(reason(trajectory(many)), RejectReason::kMalformed);
  many.pop_back();
  EXPECT_EQ(reason(trajectory(many)), RejectReason::kNone);
}

TEST(CommandValidation, JogVelocityAndDeadline) {
  const rt::Nanos max_deadline = context().max_jog_deadline_ns;
  Verdict ok = validate_command(jog(-4.0, max_deadline), context());
  ASSERT_TRUE(ok.accepted()) << ok.message;
  EXPECT_EQ(ok.command.values[0], -4.0);
  EXPECT_EQ(ok.command.deadline_ns, max_deadline);
  EXPECT_EQ(reason(jog(4.01, 1000)), RejectReason::kOutOfLimits);
  EXPECT_EQ(reason(jog(-4.01, 1000)), RejectReason::kOutOfLimits);
  EXPECT_EQ(reason(jog(1.0, 0)), RejectReason::kOutOfLimits);  // no deadman, no jog
  EXPECT_EQ(reason(jog(1.0, -5)), RejectReason::kOutOfLimits);
  EXPECT_EQ(reason(jog(1.0, max_deadline + 1)), RejectReason::kOutOfLimits);
}

TEST(CommandValidation, GainsMustBeNonNegative) {
  CommandRequest r = request(CommandKind::kSetGains);
  r.axes = {"shoulder", "elbow"};
  r.gains = AxisGains{400.0, 10.0, 40.0, 0.0};
  Verdict ok = validate_command(r, context());
  ASSERT_TRUE(ok.accepted());
  EXPECT_EQ(ok.command.axis_count, 2);
  EXPECT_EQ(ok.command.gains.kd, 40.0);
  r.gains.ki = -0.1;
  EXPECT_EQ(reason(r), RejectReason::kOutOfLimits);
}

TEST(CommandValidation, EveryRejectionCarriesAMessage) {
  const CommandRequest rejected[] = {move({"wrist"}, {0.0}), move({"elbow"}, {kNaN}), move({"elbow"}, {9.0}),
                                     jog(1.0, 0), trajectory({})};
  for (const auto& r : rejected) {
    Verdict v = validate_command(r, context());
    EXPECT_FALSE(v.accepted());
    EXPECT_FALSE(v.message.empty()) << reject_reason_name(v.reason);
  }
  EXPECT_NE(validate_command(move({"wrist"}, {0.0}), context()).message.find("wrist"), std::string::npos);
}

using Status = SequenceTracker::Status;

TEST(SequenceTracker, StaleAndReplayedSequencesAreRefused) {
  SequenceTracker t;
  EXPECT_EQ(t.advance("a", 1, 100), Status::kFresh);
  EXPECT_EQ(t.advance("a", 1, 555), Status::kStale);  // same number, another request: a replay
  EXPECT_EQ(t.advance("a", 2, 101), Status::kFresh);
  EXPECT_EQ(t.advance("b", 1, 100), Status::kFresh);  // clients are independent
  EXPECT_EQ(t.advance("a", 1, 100), Status::kStale);  // reordered: below the last number
  EXPECT_EQ(t.advance("c", 0, 1), Status::kStale);    // numbers start at 1
  EXPECT_EQ(t.lost(), 0u);
}

TEST(SequenceTracker, RetransmissionIsRecognisedAndAnsweredFromMemory) {
  SequenceTracker t;
  EXPECT_EQ(t.advance("a", 1, 100), Status::kFresh);
  EXPECT_EQ(t.last_reply("a"), nullptr);
  EXPECT_EQ(t.advance("a", 1, 100), Status::kRepeat);  // before the reply exists
  Reply r;
  r.client_id = "a";
  r.request_id = 100;
  r.reason = RejectReason::kOutOfLimits;
  r.message = "too far";
  t.remember_reply("a", r);
  EXPECT_EQ(t.advance("a", 1, 100), Status::kRepeat);
  ASSERT_NE(t.last_reply("a"), nullptr);
  EXPECT_EQ(t.last_reply("a")->message, "too far");
  EXPECT_EQ(t.advance("a", 2, 101), Status::kFresh);
  EXPECT_EQ(t.last_reply("a"), nullptr);  // the memory is of the last request only
}

TEST(SequenceTracker, GapsCountAsLost) {
  SequenceTracker t;
  EXPECT_EQ(t.advance("a", 1, 1), Status::kFresh);
  EXPECT_EQ(t.advance("a", 5, 5), Status::kFresh);
  EXPECT_EQ(t.lost(), 3u);
  EXPECT_EQ(t.advance("b", 10, 10), Status::kFresh);  // a new client's start is not a gap
  EXPECT_EQ(t.lost(), 3u);
}

TEST(SequenceTracker, MemoryIsBoundedAndTheLeastRecentClientIsForgotten) {
  SequenceTracker t(3);
  EXPECT_EQ(t.advance("a", 5, 5), Status::kFresh);
  EXPECT_EQ(t.advance("b", 5, 5), Status::kFresh);
  EXPECT_EQ(t.advance("c", 5, 5), Status::kFresh);
  EXPECT_EQ(t.advance("a", 6, 6), Status::kFresh);  // a is now the most recent, b the least
  EXPECT_EQ(t.advance("d", 1, 1), Status::kFresh);  // evicts b
  EXPECT_EQ(t.clients(), 3u);
  EXPECT_EQ(t.advance("a", 6, 7), Status::kStale);  // a is still remembered
  EXPECT_EQ(t.advance("b", 1, 1), Status::kFresh);  // b was forgotten: starts afresh
  for (int i = 0; i < 1000; ++i) {
    t.advance("flood-" + std::to_string(i), 1, 1);
    EXPECT_LE(t.clients(), 3u);
  }
  EXPECT_EQ(t.advance("flood-999", 1, 2), Status::kStale);
}

// The owner's motion check has the last word on motion commands that passed everything else,
// and is not asked about anything else.
TEST(CommandValidation, TheOwnersMotionCheckRefusesWithItsReason) {
  ValidationContext c = context();
  int asked = 0;
  c.motion_check = [&asked](const Command& cmd) -> std::string {
    ++asked;
    return cmd.kind == CommandKind::kTrajectory && cmd.waypoints[0].time_s < 1.0 ? "too fast from here" : "";
  };
  const Verdict slow = validate_command(trajectory({{2.0, {0.5, 0.5}}}), c);
  EXPECT_TRUE(slow.accepted()) << slow.message;
  const Verdict fast = validate_command(trajectory({{0.2, {0.5, 0.5}}}), c);
  EXPECT_EQ(fast.reason, RejectReason::kOutOfLimits);
  EXPECT_EQ(fast.message, "too fast from here");
  EXPECT_EQ(asked, 2);
  EXPECT_TRUE(validate_command(request(CommandKind::kDisable), c).accepted());
  EXPECT_EQ(reason(trajectory({{0.2, {9.0, 0.5}}}), c), RejectReason::kOutOfLimits);  // the soft limit first
  EXPECT_EQ(asked, 2) << "neither a disable nor a command refused earlier is passed on";
}

// The owner's state check refuses, as a wrong state, what only the owner can judge (set-gains
// while the law in use has no gains), after every other check.
TEST(CommandValidation, TheOwnersStateCheckRefusesAsAWrongState) {
  ValidationContext c = context();
  int asked = 0;
  c.state_check = [&asked](const Command& cmd) -> std::string {
    ++asked;
    return cmd.kind == CommandKind::kSetGains ? "the law in use takes no gains" : "";
  };
  CommandRequest gains = request(CommandKind::kSetGains);
  gains.axes = {"elbow"};
  gains.gains = AxisGains{1.0, 0.0, 0.1, 0.0};
  const Verdict refused = validate_command(gains, c);
  EXPECT_EQ(refused.reason, RejectReason::kWrongState);
  EXPECT_EQ(refused.message, "the law in use takes no gains");
  EXPECT_TRUE(validate_command(request(CommandKind::kDisable), c).accepted());
  EXPECT_EQ(asked, 2);
  gains.gains.kp = std::nan("");
  EXPECT_EQ(reason(gains, c), RejectReason::kNonFinite) << "the field checks come first";
  EXPECT_EQ(asked, 2);
}

// A Cartesian move: x, y, z, finite, from rest only, for the group served; the owner's motion
// check walks the line and completes the command with what it found.
TEST(CommandValidation, ACartesianMoveIsCheckedAndCompletedByTheOwner) {
  ValidationContext c = context();
  c.group = "arm";
  c.motion_check = [](Command& cmd) -> std::string {
    if (cmd.cartesian_target_m[2] < -1.0) return "out of reach at s = 0.5 m";
    cmd.duration_s = 0.75;
    cmd.checked_from_rad[1] = 0.25;
    return "";
  };
  CommandRequest r = request(CommandKind::kMoveCartesian);
  r.values = {0.1, 0.2, -0.5};
  const Verdict ok = validate_command(r, c);
  ASSERT_TRUE(ok.accepted()) << ok.message;
  EXPECT_EQ(ok.command.cartesian_target_m[0], 0.1);
  EXPECT_EQ(ok.command.cartesian_target_m[1], 0.2);
  EXPECT_EQ(ok.command.cartesian_target_m[2], -0.5);
  EXPECT_EQ(ok.command.duration_s, 0.75);
  EXPECT_EQ(ok.command.checked_from_rad[1], 0.25);

  CommandRequest far = r;
  far.values = {0.0, 0.0, -2.0};
  const Verdict refused = validate_command(far, c);
  EXPECT_EQ(refused.reason, RejectReason::kOutOfLimits);
  EXPECT_EQ(refused.message, "out of reach at s = 0.5 m");

  CommandRequest two = r;
  two.values = {0.1, 0.2};
  EXPECT_EQ(reason(two, c), RejectReason::kMalformed);
  CommandRequest nan = r;
  nan.values[1] = kNaN;
  EXPECT_EQ(reason(nan, c), RejectReason::kNonFinite);
  CommandRequest backwards = r;
  backwards.duration_s = -1.0;
  EXPECT_EQ(reason(backwards, c), RejectReason::kOutOfLimits);
  CommandRequest other = r;
  other.group = "leg";
  EXPECT_EQ(reason(other, c), RejectReason::kMalformed);
  CommandRequest named = r;
  named.group = "arm";
  EXPECT_TRUE(validate_command(named, c).accepted());
  EXPECT_EQ(reason(r, context(GroupState::kMoving)), RejectReason::kWrongState);
  EXPECT_EQ(reason(r, context(GroupState::kDisabled)), RejectReason::kWrongState);
}

CommandRequest impedance_gains(const std::string& axis, double k, double b) {
  CommandRequest r = request(CommandKind::kImpedanceGains);
  r.task_axis = axis;
  r.stiffness = k;
  r.damping = b;
  return r;
}

CommandRequest force_target(const std::string& axis, double f) {
  CommandRequest r = request(CommandKind::kForceTarget);
  r.task_axis = axis;
  r.force_n = f;
  return r;
}

TEST(CommandValidation, ImpedanceGainsNameATaskAxisAndArePositiveAndFinite) {
  Verdict v = validate_command(impedance_gains("rz", 40.0, 2.0), context());
  ASSERT_TRUE(v.accepted()) << v.message;
  EXPECT_EQ(v.command.task_axis, 5);
  EXPECT_EQ(v.command.stiffness, 40.0);
  EXPECT_EQ(v.command.damping, 2.0);
  EXPECT_EQ(reason(impedance_gains("w", 40.0, 2.0)), RejectReason::kUnknownAxis);
  EXPECT_EQ(reason(impedance_gains("z", kNaN, 2.0)), RejectReason::kNonFinite);
  EXPECT_EQ(reason(impedance_gains("z", 100.0, kInf)), RejectReason::kNonFinite);
  EXPECT_EQ(reason(impedance_gains("z", 0.0, 2.0)), RejectReason::kOutOfLimits);
  EXPECT_EQ(reason(impedance_gains("z", 100.0, -1.0)), RejectReason::kOutOfLimits);
}

TEST(CommandValidation, ForceTargetsActAlongTranslationsWhileTracking) {
  Verdict v = validate_command(force_target("y", -8.0), context());
  ASSERT_TRUE(v.accepted()) << v.message;
  EXPECT_EQ(v.command.task_axis, 1);
  EXPECT_EQ(v.command.force_n, -8.0);
  EXPECT_EQ(reason(force_target("rx", 1.0)), RejectReason::kUnknownAxis);
  EXPECT_EQ(reason(force_target("z", kNaN)), RejectReason::kNonFinite);
  EXPECT_EQ(reason(force_target("z", 10.0), context(GroupState::kDisabled)), RejectReason::kWrongState);
  CommandRequest other = force_target("z", 10.0);
  other.group = "elsewhere";
  EXPECT_EQ(reason(other), RejectReason::kMalformed);
  // Clearing a target is fine in any state (it only returns to position).
  CommandRequest clear = request(CommandKind::kForceClear);
  clear.task_axis = "z";
  EXPECT_TRUE(validate_command(clear, context(GroupState::kDisabled)).accepted());
}

TEST(CommandValidation, TheLawsOwnRulesComeAfterTheStateCheckAndRefuseAsOutOfLimits) {
  ValidationContext c = context();
  int asked = 0;
  c.state_check = [](const Command&) -> std::string { return "the law in use is pid, not impedance"; };
  c.impedance_check = [&asked](const Command&) -> std::string {
    ++asked;
    return "too fast";
  };
  Verdict wrong_law = validate_command(impedance_gains("z", 2e6, 100.0), c);
  EXPECT_EQ(wrong_law.reason, RejectReason::kWrongState);
  EXPECT_EQ(asked, 0);  // the law's rules are not asked of a law that is not in use
  c.state_check = {};
  Verdict too_fast = validate_command(impedance_gains("z", 2e6, 100.0), c);
  EXPECT_EQ(too_fast.reason, RejectReason::kOutOfLimits);
  EXPECT_EQ(too_fast.message, "too fast");
  EXPECT_EQ(asked, 1);
  EXPECT_TRUE(validate_command(move({"elbow"}, {0.5}), c).accepted());  // other kinds never ask
  EXPECT_EQ(asked, 1);
}

}  // namespace
}  // namespace motion::dds

namespace motion::dds {
namespace {

CommandRequest identify(double duration_s, std::string path) {
  CommandRequest r = request(CommandKind::kIdentify);
  r.duration_s = duration_s;
  r.path = std::move(path);
  return r;
}

TEST(CommandValidation, IdentifyNeedsAnIdleEnabledGroupAPositiveDurationAndAnAbsolutePath) {
  ValidationContext c = context();
  c.group = "arm";
  const Verdict ok = validate_command(identify(12.5, "/tmp/arm.urdf"), c);
  ASSERT_TRUE(ok.accepted()) << ok.message;
  EXPECT_EQ(ok.command.duration_s, 12.5);
  EXPECT_STREQ(ok.command.path.data(), "/tmp/arm.urdf");
  // Not enabled, or moving: refused as a wrong state, saying what to do.
  for (GroupState s : {GroupState::kDisabled, GroupState::kEnabling, GroupState::kFault, GroupState::kStopping}) {
    const Verdict v = validate_command(identify(5.0, "/tmp/a.urdf"), context(s));
    EXPECT_EQ(v.reason, RejectReason::kWrongState);
    EXPECT_NE(v.message.find("enable first"), std::string::npos) << v.message;
  }
  EXPECT_NE(validate_command(identify(5.0, "/tmp/a.urdf"), context(GroupState::kMoving)).message.find("wait for the motion"),
            std::string::npos);
  // The duration: positive and finite.
  EXPECT_EQ(reason(identify(0.0, "/tmp/a.urdf"), c), RejectReason::kOutOfLimits);
  EXPECT_EQ(reason(identify(-1.0, "/tmp/a.urdf"), c), RejectReason::kOutOfLimits);
  EXPECT_EQ(reason(identify(kNaN, "/tmp/a.urdf"), c), RejectReason::kNonFinite);
  EXPECT_EQ(reason(identify(kInf, "/tmp/a.urdf"), c), RejectReason::kNonFinite);
  // The path: absolute (motiond's working directory is not the client's), and short enough.
  const Verdict relative = validate_command(identify(5.0, "arm.urdf"), c);
  EXPECT_EQ(relative.reason, RejectReason::kMalformed);
  EXPECT_NE(relative.message.find("not absolute"), std::string::npos) << relative.message;
  EXPECT_EQ(reason(identify(5.0, ""), c), RejectReason::kMalformed);
  EXPECT_EQ(reason(identify(5.0, "/" + std::string(kMaxPath, 'a')), c), RejectReason::kMalformed);
  EXPECT_TRUE(validate_command(identify(5.0, "/" + std::string(kMaxPath - 1, 'a')), c).accepted());
  // Another group than the one served.
  CommandRequest other = identify(5.0, "/tmp/a.urdf");
  other.group = "gantry";
  EXPECT_EQ(reason(other, c), RejectReason::kMalformed);
}

TEST(CommandValidation, TheOwnersIdentifyCheckRefusesWithItsReasonAndOnlyIdentify) {
  ValidationContext c = context();
  int calls = 0;
  c.identify_check = [&](const Command& cmd, RejectReason& r) -> std::string {
    ++calls;
    EXPECT_EQ(cmd.kind, CommandKind::kIdentify);
    r = RejectReason::kMalformed;
    return std::string("cannot write ") + cmd.path.data();
  };
  const Verdict v = validate_command(identify(5.0, "/ro/a.urdf"), c);
  EXPECT_EQ(v.reason, RejectReason::kMalformed);
  EXPECT_EQ(v.message, "cannot write /ro/a.urdf");
  EXPECT_EQ(calls, 1);
  // Not asked about a refused identify, nor about other commands.
  EXPECT_EQ(reason(identify(-1.0, "/ro/a.urdf"), c), RejectReason::kOutOfLimits);
  EXPECT_TRUE(validate_command(move({"shoulder"}, {0.5}), c).accepted());
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace motion::dds
