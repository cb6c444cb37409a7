// CanOpenBus in the cycle, over an in-memory port: what goes out (RPDOs, then SYNC), what comes
// in (TPDOs scaled into the image, EMCY, error frames, malformed frames), and the events.
#include <gtest/gtest.h>

#include <linux/can/error.h>

#include <array>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/canopen/can_error.hpp"
#include "drivers/canopen/canopen_bus.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/nmt.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::drivers::canopen {
namespace {

// A port with fixed rings: no allocation, so the cycle can be checked under the allocation trap.
class RingPort final : public CanPort {
 public:
  bool send(const CanFrame& f) noexcept override {
    if (sent_n >= sent.size()) return false;
    sent[sent_n++] = f;
    return true;
  }
  bool receive(CanFrame& f) noexcept override {
    if (rx_head == rx_tail) return false;
    f = rx[rx_head++ % rx.size()];
    return true;
  }
  bool wait_readable(rt::Nanos) noexcept override { return rx_head != rx_tail; }
  void push(const CanFrame& f) { rx[rx_tail++ % rx.size()] = f; }
  std::array<CanFrame, 4096> sent{};
  std::size_t sent_n = 0;
  std::array<CanFrame, 256> rx{};
  std::size_t rx_head = 0, rx_tail = 0;
};

struct Recorder final : public EventSink {
  struct E {
    rt::Severity s;
    rt::EventCode c;
    int axis;
    double value;
    std::array<std::uint8_t, 8> raw;
    std::size_t raw_len;
  };
  std::array<E, 64> e{};
  std::size_t n = 0;
  void post(rt::Severity s, rt::EventCode c, int axis, double value, double, const std::uint8_t* raw,
            std::size_t raw_len) noexcept override {
    if (n >= e.size()) return;
    e[n] = E{s, c, axis, value, {}, raw_len};
    for (std::size_t i = 0; i < raw_len && i < 8; ++i) e[n].raw[i] = raw[i];
    ++n;
  }
  int count(rt::EventCode c) const {
    int k = 0;
    for (std::size_t i = 0; i < n; ++i) k += e[i].c == c ? 1 : 0;
    return k;
  }
};

CanOpenBusParams two_axes() {
  CanOpenBusParams p;
  p.name = "test";
  for (int id : {1, 2}) {
    CanOpenAxisParams a;
    a.name = "j" + std::to_string(id);
    a.node_id = static_cast<std::uint8_t>(id);
    a.mode = OperatingMode::kCyclicSyncTorque;
    a.rpdos = {{{{0x6040, 0}, {0x6071, 0}}, "y:1"}};
    a.tpdos = {{{{0x6041, 0}, {0x6064, 0}}, "y:2"}, {{{0x606C, 0}, {0x6077, 0}}, "y:3"}};
    a.scaling.counts_per_rev = 4096;
    a.scaling.rated_torque_mnm = 2000;
    a.origin = "motiond.yaml:" + std::to_string(10 * id);
    p.axes.push_back(a);
  }
  return p;
}

CanFrame tpdo(std::uint32_t id, std::vector<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.len = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size() && i < 8; ++i) f.data[i] = bytes[i];
  return f;
}

struct Fixture {
  RingPort* port = nullptr;
  std::unique_ptr<CanOpenBus> bus;
  explicit Fixture(const CanOpenBusParams& p = two_axes()) {
    auto owned = std::make_unique<RingPort>();
    port = owned.get();
    bus = std::make_unique<CanOpenBus>(p, std::move(owned));
  }
};

TEST(CanOpenBus, TransmitSendsEveryRpdoThenSyncWithScaledTargets) {
  Fixture f;
  ProcessImage img;
  img.axis_count = 2;
  img.command[0].controlword = 0x000F;
  img.command[0].target_torque_nm = 1.0;   // 500 ‰ of 2 N m
  img.command[1].controlword = 0x0006;
  img.command[1].target_torque_nm = -0.2;  // −100 ‰
  Recorder ev;
  EXPECT_EQ(f.bus->transmit(0, img, ev), BusStatus::kOk);
  ASSERT_GE(f.port->sent_n, 3u);
  EXPECT_EQ(f.port->sent[0].id, 0x201u);
  EXPECT_EQ(f.port->sent[0].len, 4);
  EXPECT_EQ(f.port->sent[0].data[0], 0x0F);
  EXPECT_EQ(f.port->sent[0].data[2] | (f.port->sent[0].data[3] << 8), 500);
  EXPECT_EQ(f.port->sent[1].id, 0x202u);
  EXPECT_EQ(static_cast<std::int16_t>(f.port->sent[1].data[2] | (f.port->sent[1].data[3] << 8)), -100);
  EXPECT_TRUE(is_sync(f.port->sent[2])) << "SYNC after the RPDOs";
}

TEST(CanOpenBus, ReceiveScalesTpdosAndMarksOnlyCompleteAxesFresh) {
  Fixture f;
  Recorder ev;
  ProcessImage img;
  // axis 0: both TPDOs; axis 1: only the first.
  f.port->push(tpdo(0x181, {0x27, 0x02, 0x00, 0x04, 0x00, 0x00}));  // sw 0x0227, 1024 counts
  f.port->push(tpdo(0x281, {0x00, 0x10, 0x00, 0x00, 0xF4, 0x01}));  // 4096 counts/s, 500 ‰
  f.port->push(tpdo(0x182, {0x27, 0x02, 0x00, 0x00, 0x00, 0x00}));
  EXPECT_EQ(f.bus->receive(0, img, ev), BusStatus::kOk);
  EXPECT_TRUE(img.feedback[0].fresh);
  EXPECT_FALSE(img.feedback[1].fresh);
  EXPECT_DOUBLE_EQ(img.feedback[0].position_rad, std::numbers::pi / 2.0);
  EXPECT_DOUBLE_EQ(img.feedback[0].velocity_rad_s, 2.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(img.feedback[0].torque_nm, 1.0);
  EXPECT_TRUE(img.feedback[0].torque_reported);
  EXPECT_EQ(img.feedback[0].statusword, 0x0227);
  EXPECT_EQ(ev.n, 0u);
}

// A drive whose TPDOs carry no 6077h reports no torque: flagged, so that the cycle's samples
// carry NaN for it instead of a zero that would read as a measurement.
TEST(CanOpenBus, ADriveWithoutTorqueActualInItsTpdosReportsNoTorque) {
  CanOpenBusParams p = two_axes();
  p.axes[1].tpdos = {{{{0x6041, 0}, {0x6064, 0}}, "y:2"}, {{{0x606C, 0}}, "y:3"}};
  Fixture f(p);
  Recorder ev;
  ProcessImage img;
  for (std::uint32_t node : {1u, 2u}) {
    f.port->push(tpdo(0x180 + node, {0x27, 0x02, 0x00, 0x04, 0x00, 0x00}));
    f.port->push(tpdo(0x280 + node, node == 1 ? std::vector<std::uint8_t>{0x00, 0x10, 0x00, 0x00, 0xF4, 0x01}
                                              : std::vector<std::uint8_t>{0x00, 0x10, 0x00, 0x00}));
  }
  EXPECT_EQ(f.bus->receive(0, img, ev), BusStatus::kOk);
  ASSERT_TRUE(img.feedback[0].fresh && img.feedback[1].fresh);
  EXPECT_TRUE(img.feedback[0].torque_reported);
  EXPECT_FALSE(img.feedback[1].torque_reported);
  EXPECT_DOUBLE_EQ(img.feedback[1].torque_nm, 0.0);  // finite: the safety monitor's check holds
}

TEST(CanOpenBus, EmcyIsAnEventWithItsRawBytesAndAFaultStatuswordIsADriveFaultOnce) {
  Fixture f;
  Recorder ev;
  ProcessImage img;
  f.port->push(make_emcy(2, emcy_code::kMotorOverTemperature, 0x09));
  f.port->push(tpdo(0x182, {0x08, 0x02, 0, 0, 0, 0}));  // Fault
  f.port->push(tpdo(0x282, {0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(f.bus->receive(0, img, ev), BusStatus::kFault);
  ASSERT_EQ(ev.count(rt::EventCode::kEmergency), 1);
  EXPECT_EQ(ev.e[0].axis, 1);
  EXPECT_EQ(ev.e[0].raw_len, 8u);
  EXPECT_EQ(ev.e[0].raw[0], 0x10);
  EXPECT_EQ(ev.e[0].raw[1], 0x43);
  EXPECT_EQ(ev.count(rt::EventCode::kDriveFault), 1);
  f.port->push(tpdo(0x182, {0x08, 0x02, 0, 0, 0, 0}));
  f.port->push(tpdo(0x282, {0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(f.bus->receive(1, img, ev), BusStatus::kFault);
  EXPECT_EQ(ev.count(rt::EventCode::kDriveFault), 1) << "reported on the transition only";
}

TEST(CanOpenBus, MalformedFramesAreCountedAndAFaultAfterMInARow) {
  CanOpenBusParams p = two_axes();
  p.frame_error_limit = 3;
  Fixture f(p);
  Recorder ev;
  ProcessImage img;
  f.port->push(tpdo(0x181, {1, 2, 3, 4, 5}));     // short
  f.port->push(tpdo(0x181, {1, 2, 3, 4, 5, 6, 7}));  // long
  EXPECT_EQ(f.bus->receive(0, img, ev), BusStatus::kDegraded);
  EXPECT_EQ(ev.count(rt::EventCode::kFrameError), 0);
  f.port->push(tpdo(0x181, {0x27, 0x02, 0, 0, 0, 0}));  // a good one resets the run
  f.port->push(tpdo(0x281, {0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(f.bus->receive(1, img, ev), BusStatus::kOk);
  for (int i = 0; i < 3; ++i) f.port->push(tpdo(0x281, {1}));
  EXPECT_EQ(f.bus->receive(2, img, ev), BusStatus::kFault);
  EXPECT_EQ(ev.count(rt::EventCode::kFrameError), 1);
  EXPECT_EQ(f.bus->diagnostics(0).bad_frames, 5u);
  // Garbage on identifiers nobody uses is dropped and counted, not a fault of any axis.
  Fixture g;
  for (std::uint32_t id : {0x123u, 0x7FFu, 0x5FFu}) g.port->push(tpdo(id, {1, 2}));
  EXPECT_EQ(g.bus->receive(0, img, ev), BusStatus::kOk);
  EXPECT_EQ(g.bus->unknown_frames(), 3u);
}

TEST(CanOpenBus, ErrorPassiveWarnsBusOffLatchesUntilAcknowledged) {
  Fixture f;
  Recorder ev;
  ProcessImage img;
  f.port->push(make_can_error(false, true));
  EXPECT_EQ(f.bus->receive(0, img, ev), BusStatus::kDegraded);
  ASSERT_EQ(ev.count(rt::EventCode::kBusErrorPassive), 1);
  EXPECT_EQ(ev.e[0].s, rt::Severity::kWarning);
  f.port->push(make_can_error(true, false));
  EXPECT_EQ(f.bus->receive(1, img, ev), BusStatus::kFault);
  EXPECT_EQ(ev.count(rt::EventCode::kBusOff), 1);
  EXPECT_TRUE(f.bus->diagnostics(0).lost && f.bus->diagnostics(1).lost);
  // The controller recovers (good frames again): still latched.
  f.port->push(tpdo(0x181, {0x27, 0x02, 0, 0, 0, 0}));
  f.port->push(tpdo(0x281, {0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(f.bus->receive(2, img, ev), BusStatus::kFault);
  EXPECT_FALSE(img.feedback[0].fresh);
  f.bus->acknowledge_faults();
  CanFrame active;
  active.flags = CanFrame::kError;
  active.id = CAN_ERR_CRTL;
  active.len = CAN_ERR_DLC;
  active.data[1] = CAN_ERR_CRTL_ACTIVE;  // the controller is error active again
  f.port->push(active);
  EXPECT_EQ(f.bus->receive(3, img, ev), BusStatus::kDegraded);  // an error frame this cycle
  f.port->push(tpdo(0x181, {0x27, 0x02, 0, 0, 0, 0}));
  f.port->push(tpdo(0x281, {0, 0, 0, 0, 0, 0}));
  f.port->push(tpdo(0x182, {0x27, 0x02, 0, 0, 0, 0}));
  f.port->push(tpdo(0x282, {0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(f.bus->receive(4, img, ev), BusStatus::kOk);
}

TEST(CanOpenBus, TheCycleDoesNotAllocate) {
  Fixture f;
  Recorder ev;
  ProcessImage img;
  img.axis_count = 2;
  std::uint64_t allocations = 0;
  for (int k = 0; k < 1000; ++k) {
    f.port->sent_n = 0;
    f.port->push(tpdo(0x181, {0x27, 0x02, 0, 0, 0, 0}));
    f.port->push(tpdo(0x281, {0, 0, 0, 0, 0, 0}));
    f.port->push(tpdo(0x182, {0x27, 0x02, 0, 0, 0, 0}));
    f.port->push(tpdo(0x282, {0, 0, 0, 0, 0, 0}));
    f.port->push(make_emcy(1, 0, 0));
    test::arm_alloc_trap();
    f.bus->receive(k * rt::kNanosPerMilli, img, ev);
    f.bus->transmit(k * rt::kNanosPerMilli, img, ev);
    allocations += test::disarm_alloc_trap();
  }
  EXPECT_EQ(allocations, 0u);
}

TEST(CanOpenBus, ConfigurationErrorsNameTheirOrigin) {
  {
    CanOpenBusParams p = two_axes();
    p.axes[1].rpdos = {{{{0x6040, 0}, {0x607A, 0}}, "motiond.yaml:44:9"}};  // CST without 6071h
    try {
      Fixture f(p);
      FAIL();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("6071h"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("motiond.yaml:20"), std::string::npos) << e.what();
    }
  }
  {
    CanOpenBusParams p = two_axes();
    p.axes[0].tpdos[0].objects = {{0x6041, 0}, {0x6064, 0}, {0x606C, 0}};
    p.axes[0].tpdos[0].origin = "motiond.yaml:31:5";
    try {
      Fixture f(p);
      FAIL();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("motiond.yaml:31:5"), std::string::npos) << e.what();
    }
  }
  {
    CanOpenBusParams p = two_axes();
    p.axes[1].node_id = 1;
    EXPECT_THROW(Fixture f(p), std::invalid_argument);
  }
  {
    CanOpenBusParams p = two_axes();
    p.axes.push_back(p.axes[0]);
    p.axes.back().node_id = 3;
    try {
      Fixture f(p);
      FAIL() << "3 such axes exceed 80 % of 1 Mbit/s at 1 kHz";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("2 axes with this mapping fit"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace motion::drivers::canopen
