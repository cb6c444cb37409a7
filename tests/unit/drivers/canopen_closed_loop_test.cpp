// CanOpenBus against the simulated drive node, both in this process on simulated time: a frame
// the master sends reaches the node at once and the node's answers queue for the master. The
// same protocol exchange as on vcan, deterministic and independent of the machine's load.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <thread>

#include "drivers/canopen/canopen_bus.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "rt/clock.hpp"
#include "tools/motion-drive-sim/drive_node.hpp"

namespace motion::drivers::canopen {
namespace {

using cia402::DriveState;
using cia402::Goal;

class Rig;

// The drives' side of the wire: what they send queues for the master.
class NodePort final : public CanPort {
 public:
  explicit NodePort(std::deque<CanFrame>& to_master, const rt::Nanos& now) : q_(to_master), now_(now) {}
  bool send(const CanFrame& f) noexcept override {
    CanFrame c = f;
    c.rx_ns = now_;
    q_.push_back(c);
    return true;
  }
  bool receive(CanFrame&) noexcept override { return false; }
  bool wait_readable(rt::Nanos) noexcept override { return false; }

 private:
  std::deque<CanFrame>& q_;
  const rt::Nanos& now_;
};

// The master's side: sending delivers to every node at once (and echoes SYNC back, stamped).
class MasterPort final : public CanPort {
 public:
  MasterPort(Rig& rig) : rig_(rig) {}
  bool send(const CanFrame& f) noexcept override;
  bool receive(CanFrame& f) noexcept override;
  bool wait_readable(rt::Nanos timeout) noexcept override;

 private:
  Rig& rig_;
};

class Rig {
 public:
  Rig(const std::vector<int>& nodes, const drivesim::FaultFlags& flags = {}) : node_port_(to_master_, now_) {
    now_ = rt::monotonic_now();
    for (const int n : nodes) {
      drives_.push_back(std::make_unique<drivesim::DriveNode>(static_cast<std::uint8_t>(n), drivesim::PlantParams{},
                                                              flags, 7u + static_cast<std::uint32_t>(n)));
      drives_.back()->power_up(now_, node_port_);
    }
  }
  void deliver(const CanFrame& f) {
    CanFrame c = f;
    c.rx_ns = now_;
    for (auto& d : drives_) d->on_frame(c, now_, node_port_);
    if (f.id == cob::kSync) {
      c.flags = CanFrame::kEcho;
      to_master_.push_back(c);
    }
  }
  // Set-up runs on the real clock (the master's deadlines do); the cycle on simulated time.
  void idle(rt::Nanos dt) {
    std::this_thread::sleep_for(std::chrono::nanoseconds(dt));
    now_ = rt::monotonic_now();
    for (auto& d : drives_) d->tick(now_, node_port_);
  }
  void set_time(rt::Nanos t) {
    now_ = t;
    for (auto& d : drives_) d->tick(now_, node_port_);
  }
  drivesim::DriveNode& drive(std::size_t i) { return *drives_[i]; }
  std::deque<CanFrame>& to_master() { return to_master_; }
  rt::Nanos now() const { return now_; }
  NodePort& node_port() { return node_port_; }

 private:
  rt::Nanos now_ = 0;
  std::deque<CanFrame> to_master_;
  NodePort node_port_;
  std::vector<std::unique_ptr<drivesim::DriveNode>> drives_;
};

bool MasterPort::send(const CanFrame& f) noexcept {
  rig_.deliver(f);
  return true;
}
bool MasterPort::receive(CanFrame& f) noexcept {
  if (rig_.to_master().empty()) return false;
  f = rig_.to_master().front();
  rig_.to_master().pop_front();
  return true;
}
bool MasterPort::wait_readable(rt::Nanos timeout) noexcept {
  if (rig_.to_master().empty()) rig_.idle(std::min<rt::Nanos>(timeout, rt::kNanosPerMilli));
  return !rig_.to_master().empty();
}

struct Sink final : public EventSink {
  struct E {
    std::uint64_t cycle;
    rt::EventCode code;
    int axis;
    double value;
  };
  std::vector<E> e;  // reserved up front: the cycle never grows it past the reserve in these tests
  std::uint64_t cycle = 0;
  Sink() { e.reserve(256); }
  void post(rt::Severity, rt::EventCode c, int axis, double value, double, const std::uint8_t*, std::size_t) noexcept override {
    if (e.size() < e.capacity()) e.push_back({cycle, c, axis, value});
  }
  const E* first(rt::EventCode c, int axis = -2) const {
    for (const auto& x : e) {
      if (x.code == c && (axis == -2 || x.axis == axis)) return &x;
    }
    return nullptr;
  }
};

CanOpenBusParams params(const std::vector<int>& nodes, OperatingMode mode) {
  CanOpenBusParams p;
  p.name = "loop";
  for (const int id : nodes) {
    CanOpenAxisParams a;
    a.name = "a" + std::to_string(id);
    a.node_id = static_cast<std::uint8_t>(id);
    a.mode = mode;
    const std::uint16_t target = mode == OperatingMode::kCyclicSyncPosition   ? 0x607A
                                 : mode == OperatingMode::kCyclicSyncVelocity ? 0x60FF
                                                                              : 0x6071;
    a.rpdos.push_back({{{0x6040, 0}, {target, 0}}, "r1"});
    a.tpdos.push_back({{{0x6041, 0}, {0x6064, 0}}, "t1"});
    a.tpdos.push_back({{{0x606C, 0}, {0x1013, 0}}, "t2"});
    a.scaling.counts_per_rev = 131072;
    a.scaling.rated_torque_mnm = 1000;
    p.axes.push_back(a);
  }
  return p;
}

// A minimal master cycle: enable, then follow q0 + A(1 − cos ωt); computed torque for CST on the
// simulated plant's own parameters; group stop on any fault.
struct Loop {
  Rig& rig;
  CanOpenBus& bus;
  OperatingMode mode;
  Sink sink;
  ProcessImage img;
  rt::Nanos t0 = 0;
  long enabled_at = -1;
  std::array<double, kMaxAxes> q0{};
  bool group_stop = false;
  bool master_alive = true;
  double worst_error = 0.0;
  double max_excursion = 0.0;  ///< largest |q − q0| seen on axis 0
  std::array<double, kMaxAxes> prev_ref{};

  void cycle(long k, double amplitude = 0.5) {
    const rt::Nanos t_k = t0 + k * rt::kNanosPerMilli;
    rig.set_time(t_k);
    sink.cycle = static_cast<std::uint64_t>(k);
    if (!master_alive) return;
    const BusStatus s = bus.receive(t_k, img, sink);
    group_stop = group_stop || s == BusStatus::kFault;
    const Goal g = group_stop ? Goal::kQuickStop : Goal::kEnabled;
    bool all = true;
    for (std::size_t i = 0; i < bus.axis_count(); ++i) {
      all = all && cia402::decode_state(img.feedback[i].statusword) == DriveState::kOperationEnabled;
    }
    if (all && enabled_at < 0) {
      enabled_at = k;
      for (std::size_t i = 0; i < bus.axis_count(); ++i) q0[i] = img.feedback[i].position_rad;
    }
    const double t = enabled_at >= 0 ? static_cast<double>(k - enabled_at) * 1e-3 : 0.0;
    const double w = 2.0 * M_PI;
    for (std::size_t i = 0; i < bus.axis_count(); ++i) {
      const AxisFeedback& fb = img.feedback[i];
      AxisCommand& c = img.command[i];
      const DriveState st = cia402::decode_state(fb.statusword);
      c.controlword = cia402::next_controlword(st, g);
      c.mode = mode;
      const double ref = enabled_at >= 0 ? q0[i] + amplitude * (1 - std::cos(w * t)) : fb.position_rad;
      if (enabled_at >= 0 && k > enabled_at + 100 && fb.fresh && !group_stop) {
        // q(k) was sampled at SYNC k−1, which applied ref(k−1), one target step after ref(k−2).
        worst_error = std::max(worst_error, std::abs(fb.position_rad - prev_ref[i]) - std::abs(prev_ref[i] - ref_before_[i]));
      }
      if (i == 0 && enabled_at >= 0) max_excursion = std::max(max_excursion, std::abs(fb.position_rad - q0[0]));
      ref_before_[i] = prev_ref[i];
      prev_ref[i] = ref;
      c.target_position_rad = st == DriveState::kOperationEnabled ? ref : fb.position_rad;
      if (mode == OperatingMode::kCyclicSyncTorque && enabled_at >= 0 && fb.fresh) {
        const double v = fb.velocity_rad_s;
        const double rv = amplitude * w * std::sin(w * t), ra = amplitude * w * w * std::cos(w * t);
        const double wn = 30.0, kp = wn * wn, kd = 2.0 * wn;
        c.target_torque_nm = 0.01 * (ra + kp * (ref - fb.position_rad) + kd * (rv - v)) + 0.002 * v + 0.05 * std::tanh(v / 0.01);
      } else {
        c.target_torque_nm = 0.0;
      }
    }
    bus.transmit(t_k, img, sink);
  }
  std::array<double, kMaxAxes> ref_before_{};
};

struct Bench {
  Rig rig;
  std::unique_ptr<CanOpenBus> bus;
  Bench(const std::vector<int>& nodes, OperatingMode mode, const drivesim::FaultFlags& flags = {})
      : rig(nodes, flags) {
    bus = std::make_unique<CanOpenBus>(params(nodes, mode), std::make_unique<MasterPort>(rig));
  }
};

TEST(CanOpenClosedLoop, ActivateConfiguresEveryNodeBySdo) {
  Bench s({1, 2}, OperatingMode::kCyclicSyncPosition);
  ASSERT_NO_THROW(s.bus->activate());
  for (std::size_t i = 0; i < 2; ++i) {
    std::vector<std::uint8_t> v;
    ASSERT_EQ(s.rig.drive(i).read(0x1A01, 0, v), 0u);
    EXPECT_EQ(v[0], 2);
    ASSERT_EQ(s.rig.drive(i).read(0x1A01, 2, v), 0u);
    EXPECT_EQ(read_le(v.data(), 4), 0x10130020u);
    ASSERT_EQ(s.rig.drive(i).read(0x1016, 1, v), 0u);
    EXPECT_EQ(read_le(v.data(), 4), (0x7Fu << 16) | 100u);
    ASSERT_EQ(s.rig.drive(i).read(0x6007, 0, v), 0u);
    EXPECT_EQ(v[0], 3);
  }
}

TEST(CanOpenClosedLoop, ANodeThatNeverBootsFailsActivation) {
  drivesim::FaultFlags silent;
  silent.silent = true;
  Bench s({4}, OperatingMode::kCyclicSyncPosition, silent);
  CanOpenBusParams p = params({4}, OperatingMode::kCyclicSyncPosition);
  p.boot_timeout_ns = 100 * rt::kNanosPerMilli;
  CanOpenBus bus(p, std::make_unique<MasterPort>(s.rig));
  try {
    bus.activate();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("node(s) 4 did not boot"), std::string::npos) << e.what();
  }
}

TEST(CanOpenClosedLoop, CspTracksWithinTheFollowingErrorBound) {
  Bench s({1, 2}, OperatingMode::kCyclicSyncPosition);
  s.bus->activate();
  Loop l{s.rig, *s.bus, OperatingMode::kCyclicSyncPosition, {}, {}, rt::monotonic_now() + rt::kNanosPerMilli};
  for (long k = 0; k < 2000; ++k) l.cycle(k);
  ASSERT_GE(l.enabled_at, 0);
  EXPECT_LE(l.enabled_at, 10);
  EXPECT_LT(l.worst_error, 2e-3) << "beyond one target step";
  EXPECT_GT(l.max_excursion, 0.9) << "the reference swings 2·A = 1 rad";
  EXPECT_TRUE(l.sink.e.empty());
}

TEST(CanOpenClosedLoop, CstComputedTorqueTracks) {
  Bench s({1, 2}, OperatingMode::kCyclicSyncTorque);
  s.bus->activate();
  Loop l{s.rig, *s.bus, OperatingMode::kCyclicSyncTorque, {}, {}, rt::monotonic_now() + rt::kNanosPerMilli};
  for (long k = 0; k < 2000; ++k) l.cycle(k);
  ASSERT_GE(l.enabled_at, 0);
  EXPECT_LT(l.worst_error, 0.02);
  EXPECT_TRUE(l.sink.e.empty());
}

TEST(CanOpenClosedLoop, DriveFaultWithEmcyStopsTheGroupInTheNextCycle) {
  Bench s({1, 2}, OperatingMode::kCyclicSyncPosition);
  s.bus->activate();
  Loop l{s.rig, *s.bus, OperatingMode::kCyclicSyncPosition, {}, {}, rt::monotonic_now() + rt::kNanosPerMilli};
  for (long k = 0; k < 300; ++k) l.cycle(k);
  s.rig.drive(1).write(0x2000, 0, {1});
  for (long k = 300; k < 400; ++k) l.cycle(k);
  const auto* emcy = l.sink.first(rt::EventCode::kEmergency, 1);
  ASSERT_NE(emcy, nullptr);
  EXPECT_EQ(emcy->value, 0x4310);
  EXPECT_LE(emcy->cycle, 301u);  // raised at the next tick, read in the next receive
  EXPECT_NE(l.sink.first(rt::EventCode::kDriveFault, 1), nullptr);
  EXPECT_TRUE(l.group_stop);
  EXPECT_EQ(cia402::decode_state(l.img.feedback[0].statusword), DriveState::kSwitchOnDisabled)
      << "the other axis quick-stopped and is disabled";
}

TEST(CanOpenClosedLoop, HeartbeatLossIsDetectedAtTheConsumerTime) {
  Bench s({1, 2}, OperatingMode::kCyclicSyncPosition);
  s.bus->activate();
  Loop l{s.rig, *s.bus, OperatingMode::kCyclicSyncPosition, {}, {}, rt::monotonic_now() + rt::kNanosPerMilli};
  for (long k = 0; k < 200; ++k) l.cycle(k);
  s.rig.drive(1).write(0x2001, 0, {1});
  for (long k = 200; k < 400; ++k) l.cycle(k);
  const auto* lost = l.sink.first(rt::EventCode::kHeartbeatLost, 1);
  ASSERT_NE(lost, nullptr);
  // The last heartbeat came at most one producer period (20 ms) before the stop at cycle 200;
  // the consumer fires at the first check more than its time (60 ms) after it.
  const CanOpenAxisParams a = params({1, 2}, OperatingMode::kCyclicSyncPosition).axes[1];
  const auto producer = static_cast<std::uint64_t>(a.heartbeat_producer_ns / rt::kNanosPerMilli);
  const auto consumer = static_cast<std::uint64_t>(a.heartbeat_consumer_ns / rt::kNanosPerMilli);
  EXPECT_GE(lost->cycle, 200u - producer + consumer);
  EXPECT_LE(lost->cycle, 200u + consumer + 1u);
  EXPECT_EQ(l.sink.first(rt::EventCode::kHeartbeatLost, 0), nullptr);
}

TEST(CanOpenClosedLoop, SuppressedTpdosBecomeStaleAfterNCycles) {
  Bench s({1}, OperatingMode::kCyclicSyncPosition);
  s.bus->activate();
  Loop l{s.rig, *s.bus, OperatingMode::kCyclicSyncPosition, {}, {}, rt::monotonic_now() + rt::kNanosPerMilli};
  for (long k = 0; k < 200; ++k) l.cycle(k);
  s.rig.drive(0).write(0x2002, 0, {10, 0});
  for (long k = 200; k < 260; ++k) l.cycle(k);
  const auto* st = l.sink.first(rt::EventCode::kFeedbackStale, 0);
  ASSERT_NE(st, nullptr);
  // Injected after cycle 199: cycle 200 still reads the answer to SYNC 199, its own SYNC goes
  // unanswered, so cycles 201, 202, 203 read nothing and the third (N = 3) reports stale.
  EXPECT_EQ(st->cycle, 203u);
}

TEST(CanOpenClosedLoop, DrivesStopByThemselvesWhenTheMasterDies) {
  Bench s({1, 2}, OperatingMode::kCyclicSyncVelocity);
  s.bus->activate();
  Loop l{s.rig, *s.bus, OperatingMode::kCyclicSyncVelocity, {}, {}, rt::monotonic_now() + rt::kNanosPerMilli};
  for (long k = 0; k < 300; ++k) {
    for (std::size_t i = 0; i < 2; ++i) l.img.command[i].target_velocity_rad_s = 2.0;
    l.cycle(k);
  }
  std::vector<std::uint8_t> v;
  s.rig.drive(0).read(0x606C, 0, v);
  EXPECT_NE(static_cast<std::int32_t>(read_le(v.data(), 4)), 0);
  l.master_alive = false;  // no more RPDOs, SYNC or heartbeats: the drives only tick
  for (long k = 300; k < 700; ++k) l.cycle(k);
  for (std::size_t i = 0; i < 2; ++i) {
    s.rig.drive(i).read(0x6041, 0, v);
    EXPECT_EQ(cia402::decode_state(static_cast<std::uint16_t>(read_le(v.data(), 2))), DriveState::kSwitchOnDisabled);
    s.rig.drive(i).read(0x606C, 0, v);
    EXPECT_EQ(read_le(v.data(), 4), 0u);
  }
  bool emcy_8130 = false;
  for (const auto& f : s.rig.to_master()) emcy_8130 = emcy_8130 || (f.id == 0x81 && f.data[0] == 0x30 && f.data[1] == 0x81);
  EXPECT_TRUE(emcy_8130);
}

TEST(CanOpenClosedLoop, DcEstimateTracksDriftingNodeClocks) {
  drivesim::FaultFlags drift;
  drift.drift_ppm = 50.0;
  drift.offset_us = 1234.0;
  Bench s({1}, OperatingMode::kCyclicSyncPosition, drift);
  s.bus->activate();
  Loop l{s.rig, *s.bus, OperatingMode::kCyclicSyncPosition, {}, {}, rt::monotonic_now() + rt::kNanosPerMilli};
  for (long k = 0; k < 2000; ++k) l.cycle(k, 0.0);
  const auto& d = s.bus->diagnostics(0);
  EXPECT_NEAR(d.drift_ppm, 50.0, 2.0);
  EXPECT_LT(d.sync_error_ns, 20'000.0);
}

}  // namespace
}  // namespace motion::drivers::canopen
