// docs/faults.md rows 1, 2, 5, 9, 10, 11, the soft limits and the e-stop, each with its bound in
// cycles, on the daemon's own cycle (built from a config, as motiond builds it) over the
// simulated bus and on simulated time. Every cycle's command image is checked to be finite:
// nothing non-finite ever reaches a drive.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "config/loader.hpp"
#include "daemon/assembly.hpp"
#include "daemon/motion_cycle.hpp"
#include "drivers/sim/sim_bus.hpp"
#include "rt/clock.hpp"
#include "rt/cycle_loop.hpp"

namespace motion::daemon {
namespace {

using rt::EventCode;

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The embedded default with edits (pairs of from → to, each applied once).
config::Config make_config(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string yaml(config::embedded_default_yaml());
  for (const auto& [from, to] : edits) yaml = replace_once(yaml, from, to);
  return config::load_string(yaml, "fault_matrix.yaml");
}

/// Drives a MotionCycle by hand, cycle by cycle, as the loop would on simulated time.
class Rig {
 public:
  explicit Rig(const config::Config& cfg) : cfg_(cfg), cycle_(build_motion_cycle(cfg)) {
    cycle_->activate();
    bus_ = dynamic_cast<drivers::SimBus*>(&cycle_->bus(0));
    period_ = cfg.rt.period_us * rt::kNanosPerMicro;
  }
  ~Rig() { cycle_->deactivate(); }

  void step(std::uint32_t consecutive_overruns = 0, bool limit_reached = false) {
    rt::CycleTiming t;
    t.cycle = k_;
    t.period_ns = period_;
    t.t_k = static_cast<rt::Nanos>(k_ + 2) * period_;
    t.planned_wake = t.t_k - cfg_.rt.shift_us * rt::kNanosPerMicro;
    t.actual_wake = t.planned_wake;
    t.consecutive_overruns = consecutive_overruns;
    t.overrun_limit_reached = limit_reached;
    rt::PhaseTimes phases;
    cycle_->run_cycle(t, phases);
    const auto& image = cycle_->image(0);
    for (std::size_t i = 0; i < image.axis_count; ++i) {
      const auto& c = image.command[i];
      ASSERT_TRUE(std::isfinite(c.target_torque_nm) && std::isfinite(c.target_position_rad) &&
                  std::isfinite(c.target_velocity_rad_s))
          << "non-finite command to axis " << i << " in cycle " << k_;
      ASSERT_LE(std::abs(c.target_torque_nm), cfg_.axes[i].torque_limit_nm) << "cycle " << k_;
    }
    rt::Event e;
    while (cycle_->events().pop(e)) events_.push_back(e);
    CycleSample s;
    while (cycle_->samples().try_pop(s)) samples_.push_back(s);
    ++k_;
  }
  void run(std::uint64_t n) {
    for (std::uint64_t i = 0; i < n; ++i) step();
  }
  void command(GroupCommand::Type type) {
    GroupCommand c;
    c.type = type;
    ASSERT_TRUE(cycle_->commands().try_push(c));
  }

  /// First fault event with `code` (any code if nullopt) at or after cycle `from`.
  std::optional<rt::Event> fault(std::optional<EventCode> code, std::uint64_t from = 0) const {
    for (const auto& e : events_) {
      if (e.severity == rt::Severity::kFault && e.cycle >= from && (!code || e.code == *code)) return e;
    }
    return std::nullopt;
  }
  std::size_t fault_count() const {
    std::size_t n = 0;
    for (const auto& e : events_) n += e.severity == rt::Severity::kFault;
    return n;
  }
  const CycleSample& sample(std::uint64_t cycle) const { return samples_.at(cycle); }
  GroupState state() const { return samples_.back().state; }
  std::uint64_t k() const { return k_; }
  drivers::SimBus& bus() { return *bus_; }
  const std::vector<rt::Event>& events() const { return events_; }
  const std::vector<CycleSample>& samples() const { return samples_; }

 private:
  config::Config cfg_;
  std::unique_ptr<MotionCycle> cycle_;
  drivers::SimBus* bus_ = nullptr;
  rt::Nanos period_ = 0;
  std::uint64_t k_ = 0;
  std::vector<rt::Event> events_;
  std::vector<CycleSample> samples_;
};

bool stopping_for_fault(GroupState s) { return s == GroupState::kStopping || s == GroupState::kFault; }

/// A rig whose group is enabled and in the middle of the demonstration's second move
/// (waypoint [1.0, -1.2] from 2.5 s to 4.5 s), where the reference moves fastest.
Rig& moving(Rig& rig) {
  rig.run(3500);
  EXPECT_EQ(rig.state(), GroupState::kEnabled);
  EXPECT_EQ(rig.fault_count(), 0u);
  EXPECT_GT(std::abs(rig.samples().back().reference_velocity_rad_s[0]), 0.1);
  return rig;
}

TEST(FaultMatrix, Row1and2DriveFaultStopsTheGroupInTheCycleItArrives) {
  Rig rig(make_config());
  moving(rig);
  rig.bus().inject_drive_fault(1);
  const std::uint64_t at = rig.k();
  rig.run(5);
  const auto f = rig.fault(EventCode::kDriveFault);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->cycle, at);  // seen in the cycle the statusword says Fault
  EXPECT_EQ(f->axis, 1);
  EXPECT_TRUE(stopping_for_fault(rig.sample(at).state));  // group stop ≤ 1 cycle: here, 0
  rig.run(3000);
  EXPECT_EQ(rig.state(), GroupState::kFault);  // latched, no automatic re-enable
}

TEST(FaultMatrix, Row5StaleFeedbackFaultsAfterTheConfiguredCycles) {
  Rig rig(make_config());
  moving(rig);
  const std::uint64_t at = rig.k();
  rig.bus().suppress_feedback(0, 10);
  rig.run(2);
  EXPECT_FALSE(rig.fault(EventCode::kFeedbackStale)) << "two stale samples are tolerated";
  rig.run(5);
  const auto f = rig.fault(EventCode::kFeedbackStale);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->cycle, at + 2);  // the third stale sample (GroupParams::stale_limit_cycles = 3)
  EXPECT_TRUE(stopping_for_fault(rig.sample(at + 2).state));
}

TEST(FaultMatrix, Row5ATolerableStaleSampleLeavesTheVelocityEstimateAlone) {
  // The fresh sample after a stale one spans two periods; differenced over one it would read
  // twice the speed, and the filter would pass most of that jump to the damping and to the
  // velocity fault check. The estimate must move only as the motion itself does.
  Rig rig(make_config());
  moving(rig);
  const std::uint64_t at = rig.k();
  rig.bus().suppress_feedback(0, 1);
  rig.run(6);
  EXPECT_FALSE(rig.fault(EventCode::kFeedbackStale));
  const double before = rig.sample(at - 1).velocity_rad_s[0];
  ASSERT_GT(std::abs(before), 0.1);
  for (std::uint64_t c = at; c < at + 6; ++c) {
    const double ref_change = std::abs(rig.sample(c).reference_velocity_rad_s[0] - rig.sample(at - 1).reference_velocity_rad_s[0]);
    EXPECT_LE(std::abs(rig.sample(c).velocity_rad_s[0] - before), ref_change + 0.05 * std::abs(before)) << "cycle " << c - at;
  }
}

TEST(FaultMatrix, Row9OverrunsBelowTheLimitWarnTheLimitStopsTheGroup) {
  // The real loop on simulated time; the task's cycles are made 1.5 T long for a while.
  const config::Config cfg = make_config({{"overrun_limit: 10", "overrun_limit: 4"}});
  auto cycle = build_motion_cycle(cfg);
  cycle->activate();
  rt::SimClock clock;
  class Delaying final : public rt::CycleTask {
   public:
    Delaying(rt::CycleTask& inner, rt::SimClock& clock, rt::Nanos period) : inner_(inner), clock_(clock), period_(period) {}
    bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& p) noexcept override {
      const bool go = inner_.run_cycle(t, p);
      // 3 late cycles (below the limit), then a streak of 6 (above it). Each ends half a period
      // after the next planned wake, so it is one overrun and skips no cycle.
      if ((t.cycle >= 3200 && t.cycle < 3203) || (t.cycle >= 3600 && t.cycle < 3606)) {
        const rt::Nanos end = t.planned_wake + period_ * 3 / 2;
        if (end > clock_.now()) clock_.advance(end - clock_.now());
      }
      return go && t.cycle < 4500;
    }
    rt::CycleTask& inner_;
    rt::SimClock& clock_;
    rt::Nanos period_;
  } task(*cycle, clock, loop_config(cfg, 0).period_ns);
  rt::CycleLoop loop(clock, loop_config(cfg, 0), task);
  loop.run();
  std::vector<rt::Event> events;
  rt::Event e;
  while (cycle->events().pop(e)) events.push_back(e);
  cycle->deactivate();

  EXPECT_EQ(loop.stats().overruns, 9u);  // each late cycle counted once
  std::size_t warnings = 0;
  std::optional<rt::Event> limit;
  for (const auto& x : events) {
    if (x.code == EventCode::kOverrun) {
      ++warnings;
      EXPECT_EQ(x.limit, static_cast<double>(loop_config(cfg, 0).overrun_limit)) << "the warning names the configured limit";
      EXPECT_EQ(rt::overrun_lateness(x), loop_config(cfg, 0).period_ns / 2) << "and how late the cycle ended";
    }
    if (x.code == EventCode::kOverrunLimit && !limit) limit = x;
    if (x.code == EventCode::kOverrunLimit || x.severity == rt::Severity::kFault) {
      EXPECT_GE(x.cycle, 3600u) << "the short streak must not stop the group";
    }
  }
  EXPECT_EQ(warnings, 9u);  // one report per cycle that follows an overrun
  ASSERT_TRUE(limit);
  // The 4th late cycle in a row is 3603; the cycle after it sees the limit and stops the group.
  EXPECT_EQ(limit->cycle, 3604u);
  EXPECT_EQ(limit->value, limit->limit);
  bool stopped_at_limit = false;
  for (const auto& x : events) {
    stopped_at_limit = stopped_at_limit || (x.code == EventCode::kStateChange && x.cycle == 3604 &&
                                            static_cast<GroupState>(std::lround(x.value)) == GroupState::kStopping);
  }
  EXPECT_TRUE(stopped_at_limit);
}

/// Cross-check of the following-error rule: the first cycle c where |q_ref(c−1) − q(c)| exceeds
/// base + k·|v_ref(c−1)|, computed from the samples, not from the group's own arithmetic.
std::optional<std::uint64_t> first_violation(const Rig& rig, std::size_t axis, double base, double k_s, std::uint64_t from) {
  for (std::uint64_t c = from; c < rig.samples().size(); ++c) {
    const auto& prev = rig.sample(c - 1);
    const auto& now = rig.sample(c);
    if (now.state != GroupState::kEnabled && now.state != GroupState::kStopping) continue;
    const double err = std::abs(prev.reference_rad[axis] - now.position_rad[axis]);
    if (err > base + k_s * std::abs(prev.reference_velocity_rad_s[axis])) return c;
  }
  return std::nullopt;
}

void following_error_case(double k_s) {
  const std::string gain = "following_error_velocity_gain_s: " + std::to_string(k_s) + "\n    encoder";
  Rig rig(make_config({{"following_error_limit_rad: 0.2\n    encoder", "following_error_limit_rad: 0.2\n    " + gain}}));
  moving(rig);
  const std::uint64_t at = rig.k();
  rig.bus().set_blocked(0, true);  // the shoulder hits an obstacle
  rig.run(600);
  const auto f = rig.fault(EventCode::kFollowingError);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->axis, 0);
  const auto v = first_violation(rig, 0, 0.2, k_s, at);
  ASSERT_TRUE(v);
  EXPECT_GE(f->cycle, *v);
  EXPECT_LE(f->cycle, *v + 1);  // above the limit → axis fault, group stop ≤ 1 cycle
  EXPECT_DOUBLE_EQ(f->limit, 0.2 + k_s * std::abs(rig.sample(f->cycle - 1).reference_velocity_rad_s[0]));
  EXPECT_GT(f->value, f->limit);
  EXPECT_TRUE(stopping_for_fault(rig.sample(f->cycle).state));
}

TEST(FaultMatrix, Row10FollowingErrorWithAFixedLimit) { following_error_case(0.0); }
TEST(FaultMatrix, Row10FollowingErrorLimitScalesWithReferenceVelocity) { following_error_case(0.15); }

TEST(FaultMatrix, Row11NanFeedbackNeverReachesADriveAndStopsInTheSameCycle) {
  Rig rig(make_config());
  moving(rig);
  const std::uint64_t at = rig.k();
  rig.bus().inject_nan_feedback(1, 5);
  rig.run(20);  // Rig::step asserts every command is finite
  const auto f = rig.fault(EventCode::kNonFinite);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->cycle, at);
  EXPECT_EQ(f->axis, 1);
  EXPECT_TRUE(stopping_for_fault(rig.sample(at).state));
  for (std::uint64_t c = at; c < rig.k(); ++c) EXPECT_TRUE(std::isfinite(rig.sample(c).position_rad[1]));
}

TEST(FaultMatrix, SoftVelocityLimitTripsOnAnEncoderJump) {
  // A 0.05 rad jump in one 1 ms cycle reads as tens of rad/s: beyond 1.5 × 3 rad/s, while the
  // position error stays below the 0.2 rad following-error limit.
  Rig rig(make_config());
  moving(rig);
  const std::uint64_t at = rig.k();
  rig.bus().add_encoder_offset(1, 0.05);
  rig.run(3);
  const auto f = rig.fault(EventCode::kVelocityLimit);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->cycle, at);
  EXPECT_EQ(f->axis, 1);
  EXPECT_DOUBLE_EQ(f->limit, 4.5);
  EXPECT_FALSE(rig.fault(EventCode::kFollowingError));
}

TEST(FaultMatrix, SoftPositionLimitTripsInTheCycleItIsCrossed) {
  Rig rig(make_config());
  moving(rig);
  const std::uint64_t at = rig.k();
  rig.bus().add_encoder_offset(0, 3.0);  // reads beyond position_max_rad 3.2
  rig.run(3);
  const auto f = rig.fault(EventCode::kPositionLimit);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->cycle, at);
  EXPECT_DOUBLE_EQ(f->limit, 3.2);
}

TEST(FaultMatrix, TorqueLimitHoldsAgainstABlockedAxisAndIsReported) {
  // A generous following-error limit so the group keeps pushing against the obstacle.
  Rig rig(make_config({{"following_error_limit_rad: 0.2\n    encoder", "following_error_limit_rad: 5.0\n    encoder"}}));
  moving(rig);
  rig.bus().set_blocked(0, true);
  rig.run(800);  // Rig::step asserts |torque| ≤ torque_limit_nm every cycle
  bool warned = false;
  for (const auto& e : rig.events()) warned = warned || (e.code == EventCode::kTorqueSaturated && e.axis == 0);
  EXPECT_TRUE(warned);
  double peak = 0.0;
  for (const auto& s : rig.samples()) peak = std::max(peak, std::abs(s.torque_nm[0]));
  EXPECT_DOUBLE_EQ(peak, 200.0);  // it did reach the limit, and never passed it
}

TEST(FaultMatrix, EStopLatchesUntilAFaultReset) {
  Rig rig(make_config());
  moving(rig);
  const std::uint64_t at = rig.k();
  rig.command(GroupCommand::Type::kEStop);
  rig.step();
  const auto f = rig.fault(EventCode::kEStop);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->cycle, at);
  EXPECT_EQ(rig.state(), GroupState::kStopping);
  rig.run(2000);
  EXPECT_EQ(rig.state(), GroupState::kFault);
  // The ramp was a controlled stop: the reference velocity fell monotonically to zero.
  double last = std::abs(rig.sample(at).reference_velocity_rad_s[0]);
  for (std::uint64_t c = at + 1; c < rig.k(); ++c) {
    const double v = std::abs(rig.sample(c).reference_velocity_rad_s[0]);
    EXPECT_LE(v, last + 1e-12);
    last = v;
  }
  EXPECT_EQ(last, 0.0);
  rig.command(GroupCommand::Type::kEnable);  // enable while faulted: refused
  rig.run(100);
  EXPECT_EQ(rig.state(), GroupState::kFault);
  rig.command(GroupCommand::Type::kFaultReset);
  rig.run(5);
  rig.command(GroupCommand::Type::kEnable);
  rig.run(20);
  EXPECT_EQ(rig.state(), GroupState::kEnabled);
}

}  // namespace
}  // namespace motion::daemon
