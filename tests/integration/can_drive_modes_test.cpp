// Configured drive modes reach the wire: motiond's own assembly and cycle on a CANopen bus whose
// drives are the simulated CiA 402 nodes of motion-drive-sim, in this process (frames pass
// between master and nodes at once; set-up on the real clock, the cycle on simulated time). An
// axis configured CSP whose RPDO maps 6060h is sent mode 8, runs in it (6061h) and is reported as
// CSP; a CST axis on the same bus gets 10.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <thread>
#include <vector>

#include "config/loader.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "drivers/canopen/can_frame.hpp"
#include "rt/clock.hpp"
#include "tools/motion-drive-sim/drive_node.hpp"

namespace motion {
namespace {

using drivers::OperatingMode;
using drivers::canopen::CanFrame;
using drivers::canopen::CanPort;

constexpr const char* kConfig = R"(clock: sim
rt: {period_us: 1000, shift_us: 200, priority: 0, lock_memory: false}
dds: {enabled: false}
axes:
  - name: x
    torque_limit_nm: 1.0
    velocity_limit_rad_s: 5.0
    acceleration_limit_rad_s2: 50.0
    jerk_limit_rad_s3: 2000.0
    position_min_rad: -10.0
    position_max_rad: 10.0
    following_error_limit_rad: 0.5
    can:
      node_id: 1
      mode: csp
      rpdos: [[[0x6040, 0], [0x6060, 0], [0x607A, 0]]]
  - name: y
    torque_limit_nm: 1.0
    velocity_limit_rad_s: 5.0
    acceleration_limit_rad_s2: 50.0
    jerk_limit_rad_s3: 2000.0
    position_min_rad: -10.0
    position_max_rad: 10.0
    following_error_limit_rad: 0.5
    can:
      node_id: 2
      mode: cst
      rpdos: [[[0x6040, 0], [0x6060, 0], [0x6071, 0]]]
buses:
  - {name: can0, backend: canopen, interface: none, axes: [x, y]}
groups:
  - name: xy
    axes: [x, y]
    law: pid
    pid:
      gravity_feedforward: false
      gains: [{kp: 25.0, kd: 1.0}, {kp: 25.0, kd: 1.0}]
)";

/// The drives' side of the segment: every frame the master sends reaches each node at once;
/// what the nodes send queues for the master. The master's RPDO1 frames are kept per node.
class Segment {
 public:
  explicit Segment(std::vector<int> nodes) : node_port_(*this) {
    now_ = rt::monotonic_now();
    for (const int n : nodes) {
      drives_.push_back(std::make_unique<drivesim::DriveNode>(static_cast<std::uint8_t>(n), drivesim::PlantParams{},
                                                              drivesim::FaultFlags{}, 11u + static_cast<std::uint32_t>(n)));
      drives_.back()->power_up(now_, node_port_);
    }
  }
  void from_master(const CanFrame& f) {
    CanFrame c = f;
    c.rx_ns = now_;
    if (f.id > drivers::canopen::cob::kRpdo1 && f.id <= drivers::canopen::cob::kRpdo1 + 0x7F) rpdo1_.push_back(c);
    for (auto& d : drives_) d->on_frame(c, now_, node_port_);
    if (f.id == drivers::canopen::cob::kSync) {
      c.flags = CanFrame::kEcho;  // the kernel's echo of our SYNC: the DC reference
      to_master_.push_back(c);
    }
  }
  void idle(rt::Nanos dt) {
    std::this_thread::sleep_for(std::chrono::nanoseconds(dt));
    set_time(rt::monotonic_now());
  }
  void set_time(rt::Nanos t) {
    now_ = t;
    for (auto& d : drives_) d->tick(now_, node_port_);
  }
  std::deque<CanFrame>& to_master() { return to_master_; }
  drivesim::DriveNode& drive(std::size_t i) { return *drives_[i]; }
  const std::vector<CanFrame>& rpdo1() const { return rpdo1_; }
  rt::Nanos now() const { return now_; }

 private:
  class NodePort final : public CanPort {
   public:
    explicit NodePort(Segment& s) : s_(s) {}
    bool send(const CanFrame& f) noexcept override {
      CanFrame c = f;
      c.rx_ns = s_.now_;
      s_.to_master_.push_back(c);
      return true;
    }
    bool receive(CanFrame&) noexcept override { return false; }
    bool wait_readable(rt::Nanos) noexcept override { return false; }

   private:
    Segment& s_;
  };

  rt::Nanos now_ = 0;
  std::deque<CanFrame> to_master_;
  std::vector<CanFrame> rpdo1_;
  NodePort node_port_;
  std::vector<std::unique_ptr<drivesim::DriveNode>> drives_;
};

/// The master's port onto the segment.
class MasterPort final : public CanPort {
 public:
  explicit MasterPort(Segment& s) : s_(s) {}
  bool send(const CanFrame& f) noexcept override {
    s_.from_master(f);
    return true;
  }
  bool receive(CanFrame& f) noexcept override {
    if (s_.to_master().empty()) return false;
    f = s_.to_master().front();
    s_.to_master().pop_front();
    return true;
  }
  bool wait_readable(rt::Nanos timeout) noexcept override {
    if (s_.to_master().empty()) s_.idle(std::min<rt::Nanos>(timeout, rt::kNanosPerMilli));
    return !s_.to_master().empty();
  }

 private:
  Segment& s_;
};

std::int8_t mode_display(drivesim::DriveNode& node) {
  std::vector<std::uint8_t> v;
  EXPECT_EQ(node.read(0x6061, 0, v), 0u);
  return v.empty() ? 0 : static_cast<std::int8_t>(v[0]);
}

TEST(CanDriveModes, EachAxisIsSentAndReportedInItsConfiguredMode) {
  const config::Config cfg = config::load_string(kConfig, "modes.yaml", daemon::config_checks());
  Segment segment({1, 2});
  daemon::Transports transports;
  transports.can_port = [&segment](const config::BusConfig&) { return std::make_unique<MasterPort>(segment); };
  auto cycle = daemon::build_motion_cycle(cfg, transports);
  ASSERT_NO_THROW(cycle->activate());  // boots the nodes over SDO and NMT on the real clock

  daemon::GroupCommand enable;
  enable.type = daemon::GroupCommand::Type::kEnable;
  ASSERT_TRUE(cycle->commands().try_push(enable));
  const rt::Nanos t0 = segment.now();
  const rt::Nanos period = rt::kNanosPerMilli;
  std::vector<daemon::CycleSample> samples;
  samples.reserve(2000);
  bool moved = false;
  for (std::uint64_t k = 0; k < 1500; ++k) {
    rt::CycleTiming t;
    t.cycle = k;
    t.period_ns = period;
    t.t_k = t0 + static_cast<rt::Nanos>(k + 1) * period;
    t.planned_wake = t.actual_wake = t.t_k - 200 * rt::kNanosPerMicro;
    segment.set_time(t.t_k);
    rt::PhaseTimes phases;
    cycle->run_cycle(t, phases);
    daemon::CycleSample s;
    while (cycle->samples().try_pop(s)) samples.push_back(s);
    rt::Event e;
    while (cycle->events().pop(e)) ASSERT_NE(e.severity, rt::Severity::kFault) << rt::event_name(e.code) << " at " << e.cycle;
    if (!moved && cycle->group(0).state() == daemon::GroupState::kEnabled && cycle->group(0).source() == daemon::MotionSource::kHold) {
      daemon::GroupCommand move;
      move.type = daemon::GroupCommand::Type::kMove;
      move.axis_mask = 0x1;
      move.target_rad[0] = samples.back().position_rad[0] + 0.5;
      ASSERT_TRUE(cycle->commands().try_push(move));
      moved = true;
    }
  }
  cycle->deactivate();
  ASSERT_TRUE(moved) << "the group never enabled";

  // On the wire: byte 2 of each RPDO1 is 6060h (after the 16-bit controlword).
  std::size_t frames[2] = {0, 0};
  for (const CanFrame& f : segment.rpdo1()) {
    const std::size_t node = f.id - drivers::canopen::cob::kRpdo1;
    ASSERT_TRUE(node == 1 || node == 2) << std::hex << f.id;
    ASSERT_GE(f.len, 3);
    EXPECT_EQ(static_cast<std::int8_t>(f.data[2]), node == 1 ? 8 : 10) << "node " << node;
    ++frames[node - 1];
  }
  EXPECT_GT(frames[0], 1000u);
  EXPECT_GT(frames[1], 1000u);
  // In the drives: the mode each one runs.
  EXPECT_EQ(mode_display(segment.drive(0)), 8);
  EXPECT_EQ(mode_display(segment.drive(1)), 10);
  // In telemetry: each axis's mode.
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.back().mode[0], OperatingMode::kCyclicSyncPosition);
  EXPECT_EQ(samples.back().mode[1], OperatingMode::kCyclicSyncTorque);
  // And the CSP axis follows its reference by the drive's own position loop: its RPDO carries
  // no torque, so in any other mode it would not have moved.
  const daemon::CycleSample& last = samples.back();
  EXPECT_EQ(last.state, daemon::GroupState::kEnabled);
  EXPECT_NEAR(last.position_rad[0], last.reference_rad[0], 0.01);
  EXPECT_GT(std::abs(last.reference_rad[0] - samples.front().position_rad[0]), 0.4);
}

}  // namespace
}  // namespace motion
