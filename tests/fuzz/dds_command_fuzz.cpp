// libFuzzer target: command validation, the gate every network command passes (docs/faults.md rows
// 11–12). The input is read as a command request field by field — kind, group state, axis
// names or indices, raw doubles (NaN, Inf and huge values included), bounds, waypoints, a
// deadline, gains, a law name — and validated against a fixed two-axis context. Invariants:
// a verdict is either accepted with no message or refused with a reason and a message; an
// accepted command is the request resolved (distinct, known axes; every number finite and
// within its limits; waypoint times increasing; a known law), so nothing unchecked reaches
// the cycle.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "dds/command_validation.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace dds = motion::dds;

namespace {

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  double number() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(byte()) << (8 * i);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    // Half of the numbers are small and plausible, so the checks past finiteness get exercised.
    return (bits & 1u) != 0 ? static_cast<double>(static_cast<std::int16_t>(bits >> 8)) / 1000.0 : v;
  }
  std::int64_t integer() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(byte()) << (8 * i);
    // Half of them a plausible deadline (ms), the others any 64-bit value.
    return (bits & 1u) != 0 ? static_cast<std::int64_t>((bits >> 8) % 1000) * 1'000'000 : static_cast<std::int64_t>(bits);
  }
  std::string name() {
    static const char* const kNames[] = {"shoulder", "elbow", "0", "1", "2", "wrist", "", "-1", "01"};
    return kNames[byte() % 9];
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

dds::ValidationContext context(dds::GroupState state) {
  dds::ValidationContext c;
  c.axes = {dds::AxisLimits{"shoulder", -2.0, 2.0, 3.0, 10.0, 100.0}, dds::AxisLimits{"elbow", -1.0, 1.5, 4.0, 12.0, 90.0}};
  c.state = state;
  c.laws = {"pid", "ctc"};
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  dds::CommandRequest r;
  r.client_id = "fuzz";
  r.request_id = 1;
  r.sequence = 1;
  r.kind = in.byte() % 12;  // includes unknown kinds
  const auto state = static_cast<dds::GroupState>(in.byte() % dds::kGroupStateCount);
  const std::size_t axes = in.byte() % 4;
  for (std::size_t i = 0; i < axes; ++i) r.axes.push_back(in.name());
  const std::size_t values = in.byte() % 4;
  for (std::size_t i = 0; i < values; ++i) r.values.push_back(in.number());
  r.velocity_limit_rad_s = in.number();
  r.acceleration_limit_rad_s2 = in.number();
  r.jerk_limit_rad_s3 = in.number();
  r.trajectory_type = in.byte() % 4;
  const std::size_t waypoints = in.byte() % 5;
  for (std::size_t w = 0; w < waypoints; ++w) {
    dds::WaypointRequest p;
    p.time_s = in.number();
    const std::size_t n = in.byte() % 4;
    for (std::size_t i = 0; i < n; ++i) p.positions_rad.push_back(in.number());
    r.waypoints.push_back(p);
  }
  r.deadline_ns = in.integer();
  r.gains = {in.number(), in.number(), in.number(), in.number()};
  static const char* const kLaws[] = {"pid", "ctc", "", "PID", "magic"};
  r.law = kLaws[in.byte() % 5];

  const dds::ValidationContext c = context(state);
  const dds::Verdict v = dds::validate_command(r, c);
  if (!v.accepted()) {
    check(v.reason != dds::RejectReason::kNone && !v.message.empty());
    return 0;
  }
  const dds::Command& cmd = v.command;
  check(static_cast<std::uint8_t>(cmd.kind) == r.kind);
  bool seen[2] = {false, false};
  for (std::size_t i = 0; i < cmd.axis_count; ++i) {
    check(cmd.axes[i] < 2 && !seen[cmd.axes[i]]);
    seen[cmd.axes[i]] = true;
    check(std::isfinite(cmd.values[i]));
  }
  for (const double b : {cmd.velocity_limit_rad_s, cmd.acceleration_limit_rad_s2, cmd.jerk_limit_rad_s3}) {
    check(std::isfinite(b) && b >= 0.0);
  }
  switch (cmd.kind) {
    case dds::CommandKind::kMove:
      for (std::size_t i = 0; i < cmd.axis_count; ++i) {
        const auto& a = c.axes[cmd.axes[i]];
        check(cmd.values[i] >= a.position_min_rad && cmd.values[i] <= a.position_max_rad);
      }
      break;
    case dds::CommandKind::kTrajectory: {
      check(cmd.waypoint_count >= 1);
      double t = 0.0;
      for (std::size_t w = 0; w < cmd.waypoint_count; ++w) {
        check(std::isfinite(cmd.waypoints[w].time_s) && cmd.waypoints[w].time_s > t);
        t = cmd.waypoints[w].time_s;
        for (std::size_t i = 0; i < cmd.axis_count; ++i) {
          const auto& a = c.axes[cmd.axes[i]];
          const double q = cmd.waypoints[w].positions_rad[i];
          check(std::isfinite(q) && q >= a.position_min_rad && q <= a.position_max_rad);
        }
      }
      break;
    }
    case dds::CommandKind::kJog:
      check(cmd.deadline_ns > 0 && cmd.deadline_ns <= c.max_jog_deadline_ns);
      for (std::size_t i = 0; i < cmd.axis_count; ++i) {
        check(std::abs(cmd.values[i]) <= c.axes[cmd.axes[i]].velocity_limit_rad_s);
      }
      break;
    case dds::CommandKind::kSetGains:
      for (const double g : {cmd.gains.kp, cmd.gains.ki, cmd.gains.kd, cmd.gains.kaw}) check(std::isfinite(g) && g >= 0.0);
      break;
    case dds::CommandKind::kSetLaw:
      check(std::string(cmd.law.data()) == "pid" || std::string(cmd.law.data()) == "ctc");
      check(state == dds::GroupState::kDisabled);
      break;
    default: break;
  }
  return 0;
}
