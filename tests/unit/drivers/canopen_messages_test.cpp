// NMT, heartbeat, SYNC, EMCY and controller-error decoders, given good, short, long and garbage
// frames; heartbeat consumer and producer semantics (1016h / 1017h).
#include <gtest/gtest.h>

#include <linux/can/error.h>

#include <random>

#include "drivers/canopen/can_error.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/nmt.hpp"

namespace motion::drivers::canopen {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t len, std::array<std::uint8_t, 8> d = {}) {
  CanFrame f;
  f.id = id;
  f.len = len;
  f.data = d;
  return f;
}

TEST(Nmt, CommandFramesRoundTripAndBadOnesAreRefused) {
  for (const NmtCommand c : {NmtCommand::kStart, NmtCommand::kStop, NmtCommand::kEnterPreOperational,
                             NmtCommand::kResetNode, NmtCommand::kResetCommunication}) {
    const CanFrame f = make_nmt(c, 9);
    EXPECT_EQ(f.id, 0u);
    EXPECT_EQ(f.len, 2);
    NmtCommand got{};
    std::uint8_t node = 0;
    ASSERT_TRUE(decode_nmt(f, got, node));
    EXPECT_EQ(got, c);
    EXPECT_EQ(node, 9);
  }
  NmtCommand c{};
  std::uint8_t n = 0;
  EXPECT_FALSE(decode_nmt(frame(0, 1, {0x01}), c, n));          // short
  EXPECT_FALSE(decode_nmt(frame(0, 3, {0x01, 2, 3}), c, n));    // long
  EXPECT_FALSE(decode_nmt(frame(0, 2, {0x03, 2}), c, n));       // unknown command
  EXPECT_FALSE(decode_nmt(frame(0, 2, {0x01, 200}), c, n));     // node > 127
  EXPECT_FALSE(decode_nmt(frame(0x701, 2, {0x01, 1}), c, n));   // not COB-ID 0
}

TEST(Heartbeat, FramesRoundTripAndBadOnesAreRefused) {
  for (const NmtState s : {NmtState::kBootUp, NmtState::kStopped, NmtState::kOperational,
                           NmtState::kPreOperational}) {
    std::uint8_t node = 0;
    NmtState got{};
    ASSERT_TRUE(decode_heartbeat(make_heartbeat(42, s), node, got));
    EXPECT_EQ(node, 42);
    EXPECT_EQ(got, s);
  }
  std::uint8_t node = 0;
  NmtState s{};
  EXPECT_FALSE(decode_heartbeat(frame(0x705, 0), node, s));
  EXPECT_FALSE(decode_heartbeat(frame(0x705, 2, {0x05, 0}), node, s));
  EXPECT_FALSE(decode_heartbeat(frame(0x705, 1, {0x06}), node, s));
  EXPECT_FALSE(decode_heartbeat(frame(0x700, 1, {0x05}), node, s));  // node 0 does not exist
  EXPECT_FALSE(decode_heartbeat(frame(0x685, 1, {0x05}), node, s));
  EXPECT_TRUE(decode_heartbeat(frame(0x705, 1, {0x85}), node, s));   // toggle bit ignored
  EXPECT_EQ(s, NmtState::kOperational);
}

TEST(Sync, IsRecognisedWithOrWithoutCounterOnly) {
  EXPECT_TRUE(is_sync(make_sync()));
  EXPECT_EQ(make_sync().id, 0x80u);
  EXPECT_TRUE(is_sync(frame(0x80, 1, {7})));
  EXPECT_FALSE(is_sync(frame(0x80, 2)));
  EXPECT_FALSE(is_sync(frame(0x81, 0)));
}

TEST(Emcy, DecodesFieldsAndRawBytes) {
  Emergency e;
  ASSERT_TRUE(decode_emcy(frame(0x83, 8, {0x30, 0x81, 0x11, 1, 2, 3, 4, 5}), e));
  EXPECT_EQ(e.node, 3);
  EXPECT_EQ(e.error_code, 0x8130);
  EXPECT_EQ(e.error_register, 0x11);
  EXPECT_EQ(e.manufacturer, (std::array<std::uint8_t, 5>{1, 2, 3, 4, 5}));
  EXPECT_EQ(e.raw[1], 0x81);
  const CanFrame m = make_emcy(4, emcy_code::kMotorOverTemperature, 0x09);
  ASSERT_TRUE(decode_emcy(m, e));
  EXPECT_EQ(e.error_code, 0x4310);
  EXPECT_EQ(e.node, 4);
}

TEST(Emcy, ShortLongAndForeignFramesAreRefused) {
  Emergency e;
  for (const int len : {0, 1, 7}) EXPECT_FALSE(decode_emcy(frame(0x83, static_cast<std::uint8_t>(len)), e)) << len;
  EXPECT_FALSE(decode_emcy(frame(0x80, 8), e));   // that is SYNC
  EXPECT_FALSE(decode_emcy(frame(0x183, 8), e));  // TPDO1
  CanFrame err = frame(0x83, 8);
  err.flags = CanFrame::kError;
  EXPECT_FALSE(decode_emcy(err, e));
}

TEST(Decoders, GarbageNeverDecodesAsSomethingItIsNot) {
  std::mt19937 rng(1016);
  int accepted = 0;
  for (int i = 0; i < 200000; ++i) {
    CanFrame f;
    f.id = rng() & 0x7FF;
    f.len = static_cast<std::uint8_t>(rng() % 16);  // DLC beyond 8 too: must not read past data
    if (f.len > 8) f.len = 8;
    f.flags = static_cast<std::uint8_t>(rng() % 8 == 0 ? CanFrame::kError : 0);
    for (auto& b : f.data) b = static_cast<std::uint8_t>(rng());
    Emergency e;
    std::uint8_t node = 0;
    NmtState s{};
    NmtCommand c{};
    const bool is_data = !f.is_error();
    if (decode_emcy(f, e)) {
      ++accepted;
      EXPECT_TRUE(is_data && f.id > 0x80 && f.id <= 0xFF && f.len == 8);
    }
    if (decode_heartbeat(f, node, s)) {
      ++accepted;
      EXPECT_TRUE(is_data && f.id > 0x700 && f.id <= 0x77F && f.len == 1);
      EXPECT_EQ(node, f.id - 0x700);
    }
    if (decode_nmt(f, c, node)) {
      ++accepted;
      EXPECT_TRUE(is_data && f.id == 0 && f.len == 2);
    }
    CanErrorInfo info;
    EXPECT_EQ(decode_can_error(f, info), f.is_error());
  }
  EXPECT_GT(accepted, 0);
}

TEST(CanError, ClassifiesControllerStates) {
  CanErrorInfo i;
  ASSERT_TRUE(decode_can_error(make_can_error(false, true), i));
  EXPECT_TRUE(i.error_passive);
  EXPECT_FALSE(i.bus_off);
  ASSERT_TRUE(decode_can_error(make_can_error(true, false), i));
  EXPECT_TRUE(i.bus_off);
  EXPECT_FALSE(i.error_passive);
  CanFrame w;
  w.flags = CanFrame::kError;
  w.id = CAN_ERR_CRTL | CAN_ERR_PROT;
  w.len = 8;
  w.data[1] = CAN_ERR_CRTL_TX_WARNING;
  ASSERT_TRUE(decode_can_error(w, i));
  EXPECT_TRUE(i.warning);
  EXPECT_TRUE(i.other);
  EXPECT_FALSE(i.error_passive);
  CanFrame d;
  EXPECT_FALSE(decode_can_error(d, i));
}

TEST(HeartbeatConsumer, EntryEncodingIs1016hLayout) {
  EXPECT_EQ(encode_consumer_entry(0x7F, 100), 0x007F0064u);
  EXPECT_EQ(consumer_entry_node(0x007F0064u), 0x7F);
  EXPECT_EQ(consumer_entry_time_ms(0x007F0064u), 100);
}

TEST(HeartbeatConsumer, StartsWithTheFirstHeartbeatAndFiresOnceAfterTheConsumerTime) {
  constexpr rt::Nanos kTime = 50 * rt::kNanosPerMilli;
  HeartbeatConsumer c(3, kTime);
  EXPECT_FALSE(c.check(10 * kTime));  // never seen: not monitored yet (1016h semantics)
  c.on_heartbeat(NmtState::kOperational, 1000);
  EXPECT_TRUE(c.armed());
  EXPECT_FALSE(c.check(1000 + kTime));      // exactly the consumer time: still alive
  EXPECT_TRUE(c.check(1000 + kTime + 1));   // just after: lost
  EXPECT_TRUE(c.lost());
  EXPECT_FALSE(c.check(1000 + 2 * kTime));  // reported once
  c.on_heartbeat(NmtState::kOperational, 1000 + 2 * kTime);
  EXPECT_TRUE(c.lost());  // latched: a node that comes back is not trusted silently
  c.reset();
  EXPECT_FALSE(c.lost());
  EXPECT_FALSE(c.armed());
}

TEST(HeartbeatConsumer, ZeroTimeDisablesMonitoring) {
  HeartbeatConsumer c(3, 0);
  c.on_heartbeat(NmtState::kOperational, 0);
  EXPECT_FALSE(c.check(rt::kNanosPerSecond * 100));
}

TEST(HeartbeatProducer, FiresEveryPeriodWithoutBursts) {
  constexpr rt::Nanos kP = 10 * rt::kNanosPerMilli;
  HeartbeatProducer p(kP);
  int n = 0;
  for (rt::Nanos t = 0; t < 100 * kP; t += rt::kNanosPerMilli) n += p.due(t) ? 1 : 0;
  EXPECT_EQ(n, 100);
  // After a long stall one heartbeat goes out, not the missed ones.
  EXPECT_TRUE(p.due(1000 * kP));
  EXPECT_FALSE(p.due(1000 * kP + 1));
  EXPECT_FALSE(HeartbeatProducer(0).due(0));
}

}  // namespace
}  // namespace motion::drivers::canopen
