#include "dds/wire_conversion.hpp"

#include <gtest/gtest.h>

#include <random>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "motiondPubSubTypes.h"

namespace motion::dds {
namespace {

// Serializes with the generated type support and reads it back, as a remote reader would.
template <typename PubSub, typename T>
T through_cdr(T& value) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&value, &payload));
  T back;
  EXPECT_TRUE(type.deserialize(&payload, &back));
  return back;
}

TEST(WireConversion, CommandRoundTripsThroughCdr) {
  CommandRequest r;
  r.client_id = "motionctl-1-2";
  r.request_id = 42;
  r.sequence = 17;
  r.kind = static_cast<std::uint8_t>(CommandKind::kTrajectory);
  r.axes = {"shoulder", "1"};
  r.values = {0.25, -0.5};
  r.velocity_limit_rad_s = 1.5;
  r.acceleration_limit_rad_s2 = 2.5;
  r.jerk_limit_rad_s3 = 3.5;
  r.trajectory_type = 2;
  r.waypoints = {{0.5, {0.1, 0.2}}, {1.0, {0.3, 0.4}}};
  r.deadline_ns = 123456789;
  r.gains = AxisGains{1.0, 2.0, 3.0, 4.0};
  r.law = "pid";
  msg::Command wire = to_wire(r);
  CommandRequest back = from_wire(through_cdr<msg::CommandPubSubType>(wire));
  EXPECT_EQ(back.client_id, r.client_id);
  EXPECT_EQ(back.request_id, r.request_id);
  EXPECT_EQ(back.sequence, r.sequence);
  EXPECT_EQ(back.kind, r.kind);
  EXPECT_EQ(back.axes, r.axes);
  EXPECT_EQ(back.values, r.values);
  EXPECT_EQ(back.velocity_limit_rad_s, r.velocity_limit_rad_s);
  EXPECT_EQ(back.acceleration_limit_rad_s2, r.acceleration_limit_rad_s2);
  EXPECT_EQ(back.jerk_limit_rad_s3, r.jerk_limit_rad_s3);
  EXPECT_EQ(back.trajectory_type, r.trajectory_type);
  ASSERT_EQ(back.waypoints.size(), 2u);
  EXPECT_EQ(back.waypoints[1].time_s, 1.0);
  EXPECT_EQ(back.waypoints[1].positions_rad, r.waypoints[1].positions_rad);
  EXPECT_EQ(back.deadline_ns, r.deadline_ns);
  EXPECT_EQ(back.gains.kaw, 4.0);
  EXPECT_EQ(back.law, "pid");
}

TEST(WireConversion, EventRoundTripKeepsRawBytesAndName) {
  rt::Event e;
  e.sequence = 9;
  e.cycle = 1000;
  e.t_k = 5'000'000;
  e.severity = rt::Severity::kFault;
  e.code = rt::EventCode::kEmergency;
  e.axis = 1;
  e.value = 0.5;
  e.limit = 0.2;
  e.raw = {0x10, 0x23, 0x01, 0, 0, 0, 0, 0xFF};
  e.raw_len = 8;
  msg::Event wire = to_wire(e);
  EXPECT_EQ(wire.code_name().to_string(), rt::event_name(rt::EventCode::kEmergency));
  rt::Event back = from_wire(through_cdr<msg::EventPubSubType>(wire));
  EXPECT_EQ(back.sequence, 9u);
  EXPECT_EQ(back.cycle, 1000u);
  EXPECT_EQ(back.t_k, e.t_k);
  EXPECT_EQ(back.severity, rt::Severity::kFault);
  EXPECT_EQ(back.code, rt::EventCode::kEmergency);
  EXPECT_EQ(back.axis, 1);
  EXPECT_EQ(back.raw, e.raw);
  EXPECT_EQ(back.raw_len, 8);
}

TEST(WireConversion, CompactedHistogramKeepsEveryCount) {
  rt::Histogram h(1000);
  std::mt19937 rng(7);
  std::lognormal_distribution<double> d(3.0, 0.6);
  for (int i = 0; i < 20000; ++i) h.record(static_cast<rt::Nanos>(d(rng) * 1000.0));
  h.record(100'000'000);  // overflow
  HistogramSummary s = from_wire(to_wire(h));
  EXPECT_EQ(s.count, h.count());
  EXPECT_EQ(s.overflow, h.overflow());
  EXPECT_EQ(s.max, h.max());
  EXPECT_EQ(s.p99, h.percentile(0.99));
  std::uint64_t total = s.overflow;
  for (std::size_t i = 0; i < rt::Histogram::kBins; ++i) {
    const std::uint64_t got = (i >= s.first_bin && i - s.first_bin < s.counts.size()) ? s.counts[i - s.first_bin] : 0;
    EXPECT_EQ(got, h.bin(i)) << "bin " << i;
    total += got;
  }
  EXPECT_EQ(total, h.count());
}

TEST(WireConversion, StateBatchOfFullSizeFitsItsType) {
  msg::StateBatch batch;
  for (int n = 0; n < 8; ++n) batch.axis_names().push_back(std::string(32, 'x'));
  for (std::uint64_t k = 0; k < 100; ++k) {
    CycleTelemetry c;
    c.cycle = k;
    c.t_k = static_cast<rt::Nanos>(k) * 1'000'000;
    c.axis_count = 8;
    for (std::size_t i = 0; i < 8; ++i) c.axes[i].position_rad = static_cast<double>(k) + 0.1 * static_cast<double>(i);
    msg::CycleSample s;
    to_wire(c, s);
    batch.samples().push_back(s);
  }
  StateSample back = from_wire(through_cdr<msg::StateBatchPubSubType>(batch));
  ASSERT_EQ(back.cycles.size(), 100u);
  EXPECT_EQ(back.cycles[99].cycle, 99u);
  EXPECT_EQ(back.cycles[99].axes[7].position_rad, 99.0 + 0.7);
}

}  // namespace
}  // namespace motion::dds
