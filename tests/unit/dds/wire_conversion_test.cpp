#include "dds/wire_conversion.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
  EXPECT_EQ(back.duration_s, 0.0);
  EXPECT_EQ(back.group, "");

  CommandRequest cartesian;
  cartesian.kind = static_cast<std::uint8_t>(CommandKind::kMoveCartesian);
  cartesian.values = {0.03, 0.02, -0.5};
  cartesian.duration_s = 1.25;
  cartesian.group = "delta";
  msg::Command cw = to_wire(cartesian);
  const CommandRequest cback = from_wire(through_cdr<msg::CommandPubSubType>(cw));
  EXPECT_EQ(cback.values, cartesian.values);
  EXPECT_EQ(cback.duration_s, 1.25);
  EXPECT_EQ(cback.group, "delta");

  CommandRequest impedance;
  impedance.kind = static_cast<std::uint8_t>(CommandKind::kImpedanceGains);
  impedance.task_axis = "rz";
  impedance.stiffness = 45.5;
  impedance.damping = 2.25;
  impedance.force_n = -12.5;
  impedance.group = "arm";
  msg::Command iw = to_wire(impedance);
  const CommandRequest iback = from_wire(through_cdr<msg::CommandPubSubType>(iw));
  EXPECT_EQ(iback.task_axis, "rz");
  EXPECT_EQ(iback.stiffness, 45.5);
  EXPECT_EQ(iback.damping, 2.25);
  EXPECT_EQ(iback.force_n, -12.5);
  EXPECT_EQ(iback.group, "arm");
}

// The impedance's telemetry: orientation, wrench and force targets travel; under another law
// (or without a tool point) they read back absent.
TEST(WireConversion, OrientationWrenchAndForceTargetsRoundTrip) {
  CycleTelemetry with;
  with.axis_count = 6;
  with.tcp_valid = true;
  with.tcp_m = {0.6, 0.1, 0.33};
  with.tcp_quaternion = {0.5, -0.5, 0.5, 0.5};
  with.impedance = true;
  with.wrench = {0.1, -0.2, 9.2, 0.01, -0.02, 0.003};
  with.force_target_n = {std::nan(""), std::nan(""), 15.0};
  msg::CycleSample s;
  to_wire(with, s);
  const CycleTelemetry back = from_wire(through_cdr<msg::CycleSamplePubSubType>(s), GroupState::kEnabled);
  EXPECT_EQ(back.tcp_quaternion, with.tcp_quaternion);
  EXPECT_TRUE(back.impedance);
  EXPECT_EQ(back.wrench, with.wrench);
  EXPECT_TRUE(std::isnan(back.force_target_n[0]) && std::isnan(back.force_target_n[1]));
  EXPECT_EQ(back.force_target_n[2], 15.0);

  CycleTelemetry other;  // another law, no tool point: stale numbers never travel
  other.axis_count = 2;
  other.tcp_quaternion = {1.0, 0.0, 0.0, 0.0};
  other.force_target_n = {1.0, 2.0, 3.0};
  msg::CycleSample o;
  to_wire(other, o);
  const CycleTelemetry oback = from_wire(through_cdr<msg::CycleSamplePubSubType>(o), GroupState::kEnabled);
  EXPECT_FALSE(oback.impedance);
  for (double x : oback.tcp_quaternion) EXPECT_TRUE(std::isnan(x));
  for (double x : oback.force_target_n) EXPECT_TRUE(std::isnan(x));
}

// The tool point travels when there is one, and reads back absent (NaN) when there is none.
TEST(WireConversion, ToolPointRoundTripsAndItsAbsenceIsFlagged) {
  CycleTelemetry with;
  with.axis_count = 3;
  with.tcp_valid = true;
  with.tcp_m = {0.01, -0.02, -0.55};
  msg::CycleSample s;
  to_wire(with, s);
  const CycleTelemetry back = from_wire(through_cdr<msg::CycleSamplePubSubType>(s), GroupState::kEnabled);
  EXPECT_TRUE(back.tcp_valid);
  EXPECT_EQ(back.tcp_m, with.tcp_m);

  CycleTelemetry without;
  without.axis_count = 2;
  without.tcp_m = {1.0, 2.0, 3.0};  // stale numbers behind an invalid flag never travel
  msg::CycleSample n;
  to_wire(without, n);
  EXPECT_FALSE(n.tcp_valid());
  EXPECT_TRUE(std::isnan(n.tcp_x_m()) && std::isnan(n.tcp_y_m()) && std::isnan(n.tcp_z_m()));
  const CycleTelemetry none = from_wire(through_cdr<msg::CycleSamplePubSubType>(n), GroupState::kEnabled);
  EXPECT_FALSE(none.tcp_valid);
  for (double x : none.tcp_m) EXPECT_TRUE(std::isnan(x));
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

TEST(WireConversion, SignedHistogramKeepsEveryCountAtItsSignedBin) {
  rt::SignedHistogram h(100);
  std::mt19937 rng(11);
  std::normal_distribution<double> d(-400.0, 1500.0);
  for (int i = 0; i < 20000; ++i) h.record(static_cast<rt::Nanos>(std::llround(d(rng))));
  h.record(-1'000'000'000);  // underflow
  SignedHistogramSummary s = from_wire(to_wire(h));
  EXPECT_EQ(s.count, h.count());
  EXPECT_EQ(s.underflow, 1u);
  EXPECT_EQ(s.min, h.min());
  EXPECT_EQ(s.p01, h.percentile(0.01));
  EXPECT_EQ(s.abs_p99, h.abs_percentile(0.99));
  EXPECT_LT(s.first_bin, 0) << "most of the values are negative";
  std::uint64_t total = s.underflow + s.overflow;
  for (std::size_t i = 0; i < rt::SignedHistogram::kBins; ++i) {
    // The receiver's bin index n holds [n·bin_ns, (n+1)·bin_ns): the sender's bin with that lower edge.
    const std::int64_t n = h.lower_edge(i) / s.bin_ns;
    const std::int64_t at = n - s.first_bin;
    const std::uint64_t got = at >= 0 && at < static_cast<std::int64_t>(s.counts.size()) ? s.counts[static_cast<std::size_t>(at)] : 0;
    EXPECT_EQ(got, h.bin(i)) << "bin " << i;
    total += got;
  }
  EXPECT_EQ(total, h.count());
}

TEST(WireConversion, StatsCarryEachBusBlockThroughCdr) {
  BusReport ecat{"ecat0", "ethercat", {}};
  ecat.figures.reported = true;
  ecat.figures.frames_sent = 5000;
  ecat.figures.frames_lost = 3;
  ecat.figures.wkc_errors = 2;
  ecat.figures.dc_lock_restarts = 1;
  ecat.figures.slave_count = 2;
  ecat.figures.slave_state = {0x08, 0x14};
  ecat.figures.slave_state_code = {0x0000, 0x001B};
  ecat.figures.dc = true;
  for (int i = -50; i <= 70; ++i) ecat.figures.dc_phase_error.record(i * 37);
  BusReport sim{"sim0", "sim", {}};
  msg::Stats wire;
  wire.buses().push_back(to_wire(ecat));
  wire.buses().push_back(to_wire(sim));
  const StatsSample back = from_wire(through_cdr<msg::StatsPubSubType>(wire));
  ASSERT_EQ(back.buses.size(), 2u);
  const BusDiagnosticsSample& e = back.buses[0];
  EXPECT_EQ(e.name, "ecat0");
  EXPECT_EQ(e.backend, "ethercat");
  EXPECT_TRUE(e.reported);
  EXPECT_EQ(e.frames_lost, 3u);
  EXPECT_EQ(e.wkc_errors, 2u);
  EXPECT_EQ(e.dc_lock_restarts, 1u);
  EXPECT_EQ(e.slave_state, (std::vector<std::uint16_t>{0x08, 0x14}));
  EXPECT_EQ(e.slave_state_code, (std::vector<std::uint16_t>{0x0000, 0x001B}));
  EXPECT_TRUE(e.dc);
  EXPECT_EQ(e.dc_phase_error.count, ecat.figures.dc_phase_error.count());
  EXPECT_DOUBLE_EQ(e.dc_phase_error.mean, ecat.figures.dc_phase_error.mean());
  EXPECT_EQ(e.dc_phase_error.abs_max, 70 * 37);
  EXPECT_FALSE(back.buses[1].reported);
  EXPECT_FALSE(back.buses[1].dc);
  EXPECT_EQ(back.buses[1].dc_phase_error.count, 0u);
}

// The drive's torque reading travels per axis, and its absence (NaN) stays an absence.
TEST(WireConversion, MeasuredTorqueRoundTripsAndNoReadingStaysNaN) {
  CycleTelemetry c;
  c.axis_count = 3;
  c.axes[0].torque_nm = 1.0;
  c.axes[0].torque_measured_nm = -2.5;
  c.axes[1].torque_measured_nm = 0.125;
  // axes[2] keeps the default: no reading
  msg::CycleSample s;
  to_wire(c, s);
  const CycleTelemetry back = from_wire(through_cdr<msg::CycleSamplePubSubType>(s), GroupState::kEnabled);
  EXPECT_EQ(back.axes[0].torque_measured_nm, -2.5);
  EXPECT_EQ(back.axes[0].torque_nm, 1.0);
  EXPECT_EQ(back.axes[1].torque_measured_nm, 0.125);
  EXPECT_TRUE(std::isnan(back.axes[2].torque_measured_nm));
}

// The identification's state in motiond/stats: phase, progress, path, reason and figures.
TEST(WireConversion, IdentificationStatusRoundTripsInStats) {
  IdentificationStatus in;
  in.request_id = 99;
  in.phase = IdentificationPhase::kFailed;
  in.progress = 0.375;
  in.path = "/tmp/arm_id.urdf";
  in.message = "the group left enabled (stopping) in cycle 1234 while exciting: nothing written";
  in.condition_number = 27.5;
  in.r_squared = {0.99, 0.5, -0.25};
  msg::Stats wire;
  wire.identification(to_wire(in));
  const IdentificationStatus back = from_wire(through_cdr<msg::StatsPubSubType>(wire)).identification;
  EXPECT_EQ(back.request_id, 99u);
  EXPECT_EQ(back.phase, IdentificationPhase::kFailed);
  EXPECT_TRUE(back.finished());
  EXPECT_EQ(back.progress, 0.375);
  EXPECT_EQ(back.path, in.path);
  EXPECT_EQ(back.message, in.message);
  EXPECT_EQ(back.condition_number, 27.5);
  EXPECT_EQ(back.r_squared, in.r_squared);
  // A phase this reader does not know reads as a failure, never as done.
  msg::IdentificationStatus odd = to_wire(in);
  odd.phase(200);
  EXPECT_EQ(from_wire(odd).phase, IdentificationPhase::kFailed);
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
