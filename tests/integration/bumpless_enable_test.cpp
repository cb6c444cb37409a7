// Bumpless enable: after a stop, a fault reset or a law switch, enabling starts the reference at
// the measured state (position and velocity), so the law's feedback terms start at zero and the
// first torque a drive applies is the law's feedforward alone: no jump in position or torque.
//  - On the simulated 2-link arm (motiond's own assembly and cycle, drives with brakes): the
//    torque while enabling equals the model's gravity torque g(q) (closed form), and the arm
//    does not move when its brakes open.
//  - On an axis that coasts while disabled (no brake): the first applied torque is zero, where a
//    reference that started at rest would brake it with Kd·v at once.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "config/loader.hpp"
#include "control/laws/pid.hpp"
#include "control/models/two_link_arm.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/cycle/event_queue.hpp"
#include "drivers/bus.hpp"
#include "drivers/cia402/device_state_machine.hpp"

namespace motion {
namespace {

using daemon::CycleSample;
using daemon::GroupCommand;
using daemon::GroupState;

/// motiond's cycle built from a config, stepped by hand on simulated time.
class Rig {
 public:
  explicit Rig(const config::Config& cfg) : cycle_(daemon::build_motion_cycle(cfg)), period_(cfg.rt.period_us * 1000) {
    cycle_->activate();
  }
  ~Rig() { cycle_->deactivate(); }
  void command(GroupCommand::Type type, std::uint8_t law_index = 0) {
    GroupCommand c;
    c.type = type;
    c.law_index = law_index;
    ASSERT_TRUE(cycle_->commands().try_push(c));
  }
  void move_to(double shoulder_rad, double elbow_rad) {
    GroupCommand c;
    c.type = GroupCommand::Type::kMove;
    c.target_rad[0] = shoulder_rad;
    c.target_rad[1] = elbow_rad;
    ASSERT_TRUE(cycle_->commands().try_push(c));
  }
  const CycleSample& step() {
    rt::CycleTiming t;
    t.cycle = k_;
    t.period_ns = period_;
    t.t_k = static_cast<rt::Nanos>(k_ + 1) * period_;
    t.planned_wake = t.actual_wake = t.t_k;
    rt::PhaseTimes phases;
    cycle_->run_cycle(t, phases);
    CycleSample s;
    while (cycle_->samples().try_pop(s)) samples_.push_back(s);
    rt::Event e;
    while (cycle_->events().pop(e)) events_.push_back(e);
    ++k_;
    return samples_.back();
  }
  void run_until(GroupState state, std::uint64_t max_cycles) {
    for (std::uint64_t n = 0; n < max_cycles; ++n) {
      if (step().state == state) return;
    }
    FAIL() << "never reached state " << daemon::group_state_name(state);
  }
  void run(std::uint64_t cycles) {
    for (std::uint64_t n = 0; n < cycles; ++n) step();
  }
  const std::vector<CycleSample>& samples() const { return samples_; }
  const std::vector<rt::Event>& events() const { return events_; }

 private:
  std::unique_ptr<daemon::MotionCycle> cycle_;
  rt::Nanos period_;
  std::uint64_t k_ = 0;
  std::vector<CycleSample> samples_;
  std::vector<rt::Event> events_;
};

/// The embedded default without its program, with computed-torque gains too, so set-law has a
/// second law to switch to.
config::Config arm_config() {
  config::Config cfg = config::load_embedded_default();
  cfg.program.enabled = false;
  cfg.groups[0].ctc.gains = {{20.0, 1.0}, {20.0, 1.0}};
  return cfg;
}

/// From the enable command on: while the drives come up and in the cycle tracking starts, the
/// law's input is the measured state and its torque is g(q) of the arm's model; once the brakes
/// have opened the arm stays where it was (within a few encoder counts).
void expect_bumpless_enable(Rig& rig) {
  const std::size_t from = rig.samples().size();
  rig.command(GroupCommand::Type::kEnable);
  rig.run_until(GroupState::kEnabled, 200);
  rig.run(100);
  control::TwoLinkArm model;
  control::JointVector q(2), g(2);
  const double count_rad = 2.0 * std::numbers::pi / 131072.0;
  std::size_t checked = 0;
  const CycleSample* enabled_at = nullptr;
  for (std::size_t k = from; k < rig.samples().size(); ++k) {
    const CycleSample& s = rig.samples()[k];
    if (s.state == GroupState::kEnabled && enabled_at == nullptr) enabled_at = &s;
    if (s.state != GroupState::kEnabling && &s != enabled_at) continue;
    q << s.position_rad[0], s.position_rad[1];
    model.gravity(q, g);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(s.reference_rad[i], s.position_rad[i]) << "cycle " << s.cycle << " axis " << i;
      EXPECT_NEAR(s.reference_velocity_rad_s[i], s.velocity_rad_s[i], 1e-9) << "cycle " << s.cycle << " axis " << i;
      EXPECT_NEAR(s.torque_nm[i], g[static_cast<Eigen::Index>(i)], 1e-9 * std::max(1.0, std::abs(g[static_cast<Eigen::Index>(i)])))
          << "cycle " << s.cycle << " axis " << i;
    }
    ++checked;
  }
  EXPECT_GE(checked, 2u) << "enabling and the enabling cycle";
  ASSERT_NE(enabled_at, nullptr);
  for (std::size_t k = from; k < rig.samples().size(); ++k) {
    const CycleSample& s = rig.samples()[k];
    if (s.cycle < enabled_at->cycle) continue;
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(s.position_rad[i] - enabled_at->position_rad[i]), 10.0 * count_rad)
          << "cycle " << s.cycle << " axis " << i;
    }
  }
}

/// Enabled, moved away from the start (so gravity loads the arm), at rest again.
void enable_and_move(Rig& rig) {
  rig.command(GroupCommand::Type::kEnable);
  rig.run_until(GroupState::kEnabled, 200);
  rig.move_to(0.7, -0.9);
  rig.run(3000);
  ASSERT_EQ(rig.samples().back().state, GroupState::kEnabled);
  ASSERT_EQ(rig.samples().back().source, daemon::MotionSource::kHold);
}

TEST(BumplessEnable, AfterAStop) {
  Rig rig(arm_config());
  enable_and_move(rig);
  rig.command(GroupCommand::Type::kQuickStop);
  rig.run_until(GroupState::kDisabled, 1000);
  rig.run(50);
  expect_bumpless_enable(rig);
}

TEST(BumplessEnable, AfterAFaultReset) {
  Rig rig(arm_config());
  enable_and_move(rig);
  rig.command(GroupCommand::Type::kEStop);
  rig.run_until(GroupState::kFault, 1000);
  rig.run(50);
  rig.command(GroupCommand::Type::kFaultReset);
  rig.run_until(GroupState::kDisabled, 10);
  rig.run(10);
  expect_bumpless_enable(rig);
}

TEST(BumplessEnable, AfterALawSwitch) {
  Rig rig(arm_config());
  enable_and_move(rig);
  rig.command(GroupCommand::Type::kDisable);
  rig.run_until(GroupState::kDisabled, 1000);
  rig.command(GroupCommand::Type::kSetLaw, 1);  // computed torque
  rig.run(50);
  ASSERT_EQ(rig.samples().back().law, 1);
  expect_bumpless_enable(rig);
}

/// One drive on a shaft with no brake: J q̈ = τ − b q̇, integrated in fine steps. While the drive
/// is not in Operation Enabled it applies no torque and the shaft coasts.
class CoastingAxisBus final : public drivers::Bus {
 public:
  static constexpr double kInertia = 0.01;  // kg m²
  static constexpr double kViscous = 0.001;  // N m s / rad

  explicit CoastingAxisBus(double velocity_rad_s) : v_(velocity_rad_s) { dsm_.power_up_done(); }
  const std::string& name() const noexcept override { return name_; }
  std::size_t axis_count() const noexcept override { return 1; }
  void activate() override {}
  void deactivate() noexcept override {}
  drivers::BusStatus receive(rt::Nanos t_k, drivers::ProcessImage& image, rt::EventSink&) noexcept override {
    if (last_t_ != 0) {
      const int substeps = 20;
      const double h = rt::to_seconds(t_k - last_t_) / substeps;
      for (int s = 0; s < substeps; ++s) {
        v_ += h * (tau_ - kViscous * v_) / kInertia;
        q_ += h * v_;
      }
    }
    last_t_ = t_k;
    drivers::AxisFeedback& fb = image.feedback[0];
    fb.position_rad = q_;
    fb.velocity_rad_s = v_;
    fb.torque_nm = tau_;
    fb.statusword = dsm_.statusword();
    fb.sample_time_ns = fb.received_ns = t_k;
    fb.fresh = true;
    return drivers::BusStatus::kOk;
  }
  drivers::BusStatus transmit(rt::Nanos, const drivers::ProcessImage& image, rt::EventSink&) noexcept override {
    dsm_.on_controlword(image.command[0].controlword);
    tau_ = dsm_.state() == drivers::cia402::DriveState::kOperationEnabled ? image.command[0].target_torque_nm : 0.0;
    if (dsm_.state() == drivers::cia402::DriveState::kOperationEnabled && !applied_) {
      applied_ = true;
      first_applied_nm_ = tau_;
      speed_at_first_ = v_;
    }
    return drivers::BusStatus::kOk;
  }
  bool applied() const { return applied_; }
  double first_applied_nm() const { return first_applied_nm_; }
  double speed_at_first() const { return speed_at_first_; }
  double velocity() const { return v_; }

 private:
  std::string name_ = "coast";
  drivers::cia402::DeviceStateMachine dsm_;
  double q_ = 0.0, v_, tau_ = 0.0;
  rt::Nanos last_t_ = 0;
  bool applied_ = false;
  double first_applied_nm_ = 0.0, speed_at_first_ = 0.0;
};

TEST(BumplessEnable, ACoastingAxisIsCaughtWithoutATorqueStep) {
  constexpr double kV0 = 1.0, kKp = 25.0, kKd = 1.0, kDecel = 10.0;
  daemon::GroupParams p;
  p.name = "coast";
  p.dof = 1;
  p.limits[0].torque_nm = 5.0;  // above Kd·v0: a jump would not be hidden by the clip
  p.limits[0].velocity_rad_s = 3.0;
  p.limits[0].acceleration_rad_s2 = kDecel;
  p.limits[0].following_error_rad = 0.5;
  control::PidConfig pid;
  pid.axis[0] = {kKp, 0.0, kKd, 0.0};
  pid.torque_limit_nm.setConstant(1, p.limits[0].torque_nm);
  pid.gravity_feedforward = false;
  daemon::LawBundle law;
  law.law = std::make_unique<control::PidController>(1, pid, nullptr);
  std::vector<std::unique_ptr<drivers::Bus>> buses;
  buses.push_back(std::make_unique<CoastingAxisBus>(kV0));
  auto* bus = static_cast<CoastingAxisBus*>(buses.back().get());
  std::vector<std::unique_ptr<daemon::AxisGroup>> groups;
  groups.push_back(std::make_unique<daemon::AxisGroup>(p, std::move(law)));
  daemon::MotionCycle cycle(std::move(buses), std::move(groups));
  cycle.group(0).bind(0, &cycle.image(0).feedback[0], &cycle.image(0).command[0]);
  cycle.activate();

  GroupCommand enable;
  enable.type = GroupCommand::Type::kEnable;
  std::vector<CycleSample> samples;
  samples.reserve(2000);
  for (std::uint64_t k = 0; k < 1000; ++k) {
    if (k == 100) {
      ASSERT_TRUE(cycle.commands().try_push(enable));  // the estimate has settled on v0
    }
    rt::CycleTiming t;
    t.cycle = k;
    t.period_ns = rt::kNanosPerMilli;
    t.t_k = static_cast<rt::Nanos>(k + 1) * t.period_ns;
    rt::PhaseTimes phases;
    cycle.run_cycle(t, phases);
    CycleSample s;
    while (cycle.samples().try_pop(s)) samples.push_back(s);
    rt::Event e;
    while (cycle.events().pop(e)) ASSERT_NE(e.severity, rt::Severity::kFault) << rt::event_name(e.code) << " at " << e.cycle;
  }
  ASSERT_TRUE(bus->applied());
  ASSERT_GT(std::abs(bus->speed_at_first()), 0.5 * kV0) << "the axis must still coast when the drive enables";
  // e = ė = 0 at the law's input: Kp·e + Kd·ė = 0. A reference at rest would give −Kd·v.
  EXPECT_LE(std::abs(bus->first_applied_nm()), 0.01 * kKd * std::abs(bus->speed_at_first()));
  // Then the reference ramps to rest with the deceleration limit and the law brings the axis along.
  EXPECT_LT(std::abs(bus->velocity()), 0.01);
  EXPECT_EQ(samples.back().state, GroupState::kEnabled);
  EXPECT_EQ(samples.back().source, daemon::MotionSource::kHold);
}

}  // namespace
}  // namespace motion
