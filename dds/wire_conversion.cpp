#include "dds/wire_conversion.hpp"

#include <algorithm>
#include <limits>

namespace motion::dds {

void to_wire(const CycleTelemetry& in, msg::CycleSample& out) {
  out.cycle(in.cycle);
  out.t_k_ns(in.t_k);
  out.measured_ns(in.measured);
  auto& axes = out.axes();
  const std::size_t n = std::min<std::size_t>(in.axis_count, kMaxAxes);
  axes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const AxisTelemetry& a = in.axes[i];
    msg::AxisSample& s = axes[i];
    s.position_rad(a.position_rad);
    s.velocity_rad_s(a.velocity_rad_s);
    s.torque_nm(a.torque_nm);
    s.reference_rad(a.reference_rad);
    s.following_error_rad(a.following_error_rad);
    s.statusword(a.statusword);
    s.drive_state(a.drive_state);
    s.mode(static_cast<char>(a.mode));
    s.torque_measured_nm(a.torque_measured_nm);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.tcp_valid(in.tcp_valid);
  out.tcp_x_m(in.tcp_valid ? in.tcp_m[0] : nan);
  out.tcp_y_m(in.tcp_valid ? in.tcp_m[1] : nan);
  out.tcp_z_m(in.tcp_valid ? in.tcp_m[2] : nan);
  out.tcp_qw(in.tcp_valid ? in.tcp_quaternion[0] : nan);
  out.tcp_qx(in.tcp_valid ? in.tcp_quaternion[1] : nan);
  out.tcp_qy(in.tcp_valid ? in.tcp_quaternion[2] : nan);
  out.tcp_qz(in.tcp_valid ? in.tcp_quaternion[3] : nan);
  out.impedance(in.impedance);
  out.fx_n(in.wrench[0]);
  out.fy_n(in.wrench[1]);
  out.fz_n(in.wrench[2]);
  out.tx_nm(in.wrench[3]);
  out.ty_nm(in.wrench[4]);
  out.tz_nm(in.wrench[5]);
  out.force_target_x_n(in.impedance ? in.force_target_n[0] : nan);
  out.force_target_y_n(in.impedance ? in.force_target_n[1] : nan);
  out.force_target_z_n(in.impedance ? in.force_target_n[2] : nan);
}

CycleTelemetry from_wire(const msg::CycleSample& in, GroupState group_state) {
  CycleTelemetry out;
  out.cycle = in.cycle();
  out.t_k = in.t_k_ns();
  out.measured = in.measured_ns();
  out.group_state = group_state;
  const std::size_t n = std::min(in.axes().size(), kMaxAxes);
  out.axis_count = static_cast<std::uint8_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const msg::AxisSample& s = in.axes()[i];
    AxisTelemetry& a = out.axes[i];
    a.position_rad = s.position_rad();
    a.velocity_rad_s = s.velocity_rad_s();
    a.torque_nm = s.torque_nm();
    a.reference_rad = s.reference_rad();
    a.following_error_rad = s.following_error_rad();
    a.statusword = s.statusword();
    a.drive_state = s.drive_state();
    a.mode = static_cast<std::int8_t>(s.mode());
    a.torque_measured_nm = s.torque_measured_nm();
  }
  out.tcp_valid = in.tcp_valid();
  if (out.tcp_valid) out.tcp_m = {in.tcp_x_m(), in.tcp_y_m(), in.tcp_z_m()};
  if (out.tcp_valid) out.tcp_quaternion = {in.tcp_qw(), in.tcp_qx(), in.tcp_qy(), in.tcp_qz()};
  out.impedance = in.impedance();
  out.wrench = {in.fx_n(), in.fy_n(), in.fz_n(), in.tx_nm(), in.ty_nm(), in.tz_nm()};
  if (out.impedance) out.force_target_n = {in.force_target_x_n(), in.force_target_y_n(), in.force_target_z_n()};
  return out;
}

namespace {
GroupState group_state_from_wire(std::uint8_t raw) {
  return raw < kGroupStateCount ? static_cast<GroupState>(raw) : GroupState::kFault;
}
}  // namespace

StateSample from_wire(const msg::StateBatch& in) {
  StateSample out;
  out.batch_sequence = in.batch_sequence();
  out.group_state = group_state_from_wire(in.group_state());
  out.period = in.period_ns();
  for (const auto& n : in.axis_names()) out.axis_names.push_back(n.to_string());
  out.dropped_cycles = in.dropped_cycles();
  out.cycles.reserve(in.samples().size());
  for (const auto& s : in.samples()) out.cycles.push_back(from_wire(s, out.group_state));
  return out;
}

msg::HistogramData to_wire(const rt::Histogram& in) {
  msg::HistogramData out;
  out.bin_ns(in.bin_ns());
  out.count(in.count());
  out.min_ns(in.min());
  out.max_ns(in.max());
  out.mean_ns(in.mean());
  out.p50_ns(in.percentile(0.50));
  out.p99_ns(in.percentile(0.99));
  out.overflow(in.overflow());
  // Only the populated span of bins travels: a latency histogram is mostly empty.
  std::size_t first = rt::Histogram::kBins, last = 0;
  for (std::size_t i = 0; i < rt::Histogram::kBins; ++i) {
    if (in.bin(i) == 0) continue;
    first = std::min(first, i);
    last = i;
  }
  if (first == rt::Histogram::kBins) {
    out.first_bin(0);
  } else {
    out.first_bin(static_cast<std::uint32_t>(first));
    for (std::size_t i = first; i <= last; ++i) out.counts().push_back(in.bin(i));
  }
  return out;
}

HistogramSummary from_wire(const msg::HistogramData& in) {
  HistogramSummary out;
  out.bin_ns = in.bin_ns();
  out.count = in.count();
  out.min = in.min_ns();
  out.max = in.max_ns();
  out.p50 = in.p50_ns();
  out.p99 = in.p99_ns();
  out.mean = in.mean_ns();
  out.overflow = in.overflow();
  out.first_bin = in.first_bin();
  out.counts = in.counts();
  return out;
}

msg::SignedHistogramData to_wire(const rt::SignedHistogram& in) {
  msg::SignedHistogramData out;
  out.bin_ns(in.bin_ns());
  out.count(in.count());
  out.min_ns(in.min());
  out.max_ns(in.max());
  out.mean_ns(in.mean());
  out.p01_ns(in.percentile(0.01));
  out.p50_ns(in.percentile(0.50));
  out.p99_ns(in.percentile(0.99));
  out.abs_p99_ns(in.abs_percentile(0.99));
  out.abs_max_ns(in.max_abs());
  out.underflow(in.underflow());
  out.overflow(in.overflow());
  // Only the populated span travels, indexed from zero: bin i here is first_bin + i there.
  std::size_t first = rt::SignedHistogram::kBins, last = 0;
  for (std::size_t i = 0; i < rt::SignedHistogram::kBins; ++i) {
    if (in.bin(i) == 0) continue;
    first = std::min(first, i);
    last = i;
  }
  if (first == rt::SignedHistogram::kBins) {
    out.first_bin(0);
  } else {
    out.first_bin(static_cast<std::int32_t>(static_cast<std::int64_t>(first) - rt::SignedHistogram::kZeroBin));
    for (std::size_t i = first; i <= last; ++i) out.counts().push_back(in.bin(i));
  }
  return out;
}

SignedHistogramSummary from_wire(const msg::SignedHistogramData& in) {
  SignedHistogramSummary out;
  out.bin_ns = in.bin_ns();
  out.count = in.count();
  out.min = in.min_ns();
  out.max = in.max_ns();
  out.mean = in.mean_ns();
  out.p01 = in.p01_ns();
  out.p50 = in.p50_ns();
  out.p99 = in.p99_ns();
  out.abs_p99 = in.abs_p99_ns();
  out.abs_max = in.abs_max_ns();
  out.underflow = in.underflow();
  out.overflow = in.overflow();
  out.first_bin = in.first_bin();
  out.counts = in.counts();
  return out;
}

msg::BusDiagnostics to_wire(const BusReport& in) {
  const rt::BusDiagnostics& d = in.figures;
  msg::BusDiagnostics out;
  out.name(in.name.substr(0, 32));
  out.backend(in.backend.substr(0, 16));
  out.reported(d.reported);
  out.frames_sent(d.frames_sent);
  out.frames_received(d.frames_received);
  out.frames_lost(d.frames_lost);
  out.max_lost_in_row(d.max_lost_in_row);
  out.bad_frames(d.bad_frames);
  out.wkc_errors(d.wkc_errors);
  out.dc_lock_restarts(d.dc_lock_restarts);
  const std::size_t n = std::min<std::size_t>(d.slave_count, d.slave_state.size());
  out.slave_state().assign(d.slave_state.begin(), d.slave_state.begin() + static_cast<std::ptrdiff_t>(n));
  out.slave_state_code().assign(d.slave_state_code.begin(), d.slave_state_code.begin() + static_cast<std::ptrdiff_t>(n));
  out.dc(d.dc);
  out.dc_rate_ppm(d.dc_rate_ppm);
  out.dc_last_ns(d.dc_last_ns);
  if (d.dc) out.dc_phase_error(to_wire(d.dc_phase_error));
  return out;
}

BusDiagnosticsSample from_wire(const msg::BusDiagnostics& in) {
  BusDiagnosticsSample out;
  out.name = in.name().to_string();
  out.backend = in.backend().to_string();
  out.reported = in.reported();
  out.frames_sent = in.frames_sent();
  out.frames_received = in.frames_received();
  out.frames_lost = in.frames_lost();
  out.max_lost_in_row = in.max_lost_in_row();
  out.bad_frames = in.bad_frames();
  out.wkc_errors = in.wkc_errors();
  out.dc_lock_restarts = in.dc_lock_restarts();
  out.slave_state = in.slave_state();
  out.slave_state_code = in.slave_state_code();
  out.dc = in.dc();
  out.dc_rate_ppm = in.dc_rate_ppm();
  out.dc_last_ns = in.dc_last_ns();
  out.dc_phase_error = from_wire(in.dc_phase_error());
  return out;
}

msg::IdentificationStatus to_wire(const IdentificationStatus& in) {
  msg::IdentificationStatus out;
  out.request_id(in.request_id);
  out.phase(static_cast<std::uint8_t>(in.phase));
  out.progress(in.progress);
  out.path(in.path.substr(0, kMaxPath));
  out.message(in.message.substr(0, 255));
  out.condition_number(in.condition_number);
  const std::size_t n = std::min(in.r_squared.size(), kMaxAxes);
  out.r_squared().assign(in.r_squared.begin(), in.r_squared.begin() + static_cast<std::ptrdiff_t>(n));
  return out;
}

IdentificationStatus from_wire(const msg::IdentificationStatus& in) {
  IdentificationStatus out;
  out.request_id = in.request_id();
  // An unknown phase from a newer daemon reads as a failure: never as a success.
  out.phase = in.phase() < kIdentificationPhaseCount ? static_cast<IdentificationPhase>(in.phase()) : IdentificationPhase::kFailed;
  out.progress = in.progress();
  out.path = in.path().to_string();
  out.message = in.message().to_string();
  out.condition_number = in.condition_number();
  out.r_squared = in.r_squared();
  return out;
}

StatsSample from_wire(const msg::Stats& in) {
  StatsSample out;
  out.stamp = in.stamp_ns();
  out.period = in.period_ns();
  out.cycles = in.cycles();
  out.overruns = in.overruns();
  out.max_consecutive_overruns = in.max_consecutive_overruns();
  out.skipped_cycles = in.skipped_cycles();
  out.wake_latency = from_wire(in.wake_latency());
  out.compute = from_wire(in.compute());
  for (const auto& p : in.phases()) out.phases.push_back(from_wire(p));
  out.queue_drops.state = in.state_queue_drops();
  out.queue_drops.event = in.event_queue_drops();
  out.queue_drops.command = in.command_queue_drops();
  out.state_write_drops = in.state_write_drops();
  out.event_write_drops = in.event_write_drops();
  out.commands_received = in.commands_received();
  out.commands_rejected = in.commands_rejected();
  out.commands_lost = in.commands_lost();
  out.config_hash = in.config_hash().to_string();
  out.version = in.motiond_version().to_string();
  out.dds_version = in.dds_version().to_string();
  out.law = in.law().to_string();
  out.group_state = group_state_from_wire(in.group_state());
  for (const auto& n : in.axis_names()) out.axis_names.push_back(n.to_string());
  for (const auto& g : in.gains()) out.gains.push_back(AxisGains{g.kp(), g.ki(), g.kd(), g.kaw()});
  for (const auto& b : in.buses()) out.buses.push_back(from_wire(b));
  out.identification = from_wire(in.identification());
  return out;
}

msg::Event to_wire(const rt::Event& in) {
  msg::Event out;
  out.sequence_number(in.sequence);
  out.cycle(in.cycle);
  out.t_k_ns(in.t_k);
  out.severity(static_cast<std::uint8_t>(in.severity));
  out.code(static_cast<std::uint16_t>(in.code));
  out.code_name(rt::event_name(in.code));
  out.axis(in.axis);
  out.value(in.value);
  out.limit(in.limit);
  const std::size_t n = std::min<std::size_t>(in.raw_len, in.raw.size());
  out.raw().assign(in.raw.begin(), in.raw.begin() + static_cast<std::ptrdiff_t>(n));
  return out;
}

rt::Event from_wire(const msg::Event& in) {
  rt::Event out;
  out.sequence = in.sequence_number();
  out.cycle = in.cycle();
  out.t_k = in.t_k_ns();
  out.severity = static_cast<rt::Severity>(std::min<std::uint8_t>(in.severity(), 2));
  out.code = static_cast<rt::EventCode>(in.code());
  out.axis = in.axis();
  out.value = in.value();
  out.limit = in.limit();
  const std::size_t n = std::min(in.raw().size(), out.raw.size());
  std::copy_n(in.raw().begin(), n, out.raw.begin());
  out.raw_len = static_cast<std::uint8_t>(n);
  return out;
}

msg::Command to_wire(const CommandRequest& in) {
  msg::Command out;
  out.client_id(in.client_id);
  out.request_id(in.request_id);
  out.sequence_number(in.sequence);
  out.kind(in.kind);
  for (const auto& a : in.axes) out.axes().push_back(a);
  out.values(in.values);
  out.velocity_limit_rad_s(in.velocity_limit_rad_s);
  out.acceleration_limit_rad_s2(in.acceleration_limit_rad_s2);
  out.jerk_limit_rad_s3(in.jerk_limit_rad_s3);
  out.trajectory_type(in.trajectory_type);
  for (const auto& w : in.waypoints) {
    msg::Waypoint wp;
    wp.time_s(w.time_s);
    wp.positions_rad(w.positions_rad);
    out.waypoints().push_back(std::move(wp));
  }
  out.deadline_ns(in.deadline_ns);
  out.gains().kp(in.gains.kp);
  out.gains().ki(in.gains.ki);
  out.gains().kd(in.gains.kd);
  out.gains().kaw(in.gains.kaw);
  out.law(in.law);
  out.duration_s(in.duration_s);
  out.group(in.group);
  out.task_axis(in.task_axis.substr(0, 8));
  out.stiffness(in.stiffness);
  out.damping(in.damping);
  out.force_n(in.force_n);
  out.path(in.path.substr(0, kMaxPath));
  return out;
}

CommandRequest from_wire(const msg::Command& in) {
  CommandRequest out;
  out.client_id = in.client_id().to_string();
  out.request_id = in.request_id();
  out.sequence = in.sequence_number();
  out.kind = in.kind();
  for (const auto& a : in.axes()) out.axes.push_back(a.to_string());
  out.values = in.values();
  out.velocity_limit_rad_s = in.velocity_limit_rad_s();
  out.acceleration_limit_rad_s2 = in.acceleration_limit_rad_s2();
  out.jerk_limit_rad_s3 = in.jerk_limit_rad_s3();
  out.trajectory_type = in.trajectory_type();
  for (const auto& w : in.waypoints()) out.waypoints.push_back(WaypointRequest{w.time_s(), w.positions_rad()});
  out.deadline_ns = in.deadline_ns();
  out.gains = AxisGains{in.gains().kp(), in.gains().ki(), in.gains().kd(), in.gains().kaw()};
  out.law = in.law().to_string();
  out.duration_s = in.duration_s();
  out.group = in.group().to_string();
  out.task_axis = in.task_axis().to_string();
  out.stiffness = in.stiffness();
  out.damping = in.damping();
  out.force_n = in.force_n();
  out.path = in.path().to_string();
  return out;
}

msg::Reply to_wire(const Reply& in) {
  msg::Reply out;
  out.client_id(in.client_id);
  out.request_id(in.request_id);
  out.accepted(in.accepted);
  out.reason(static_cast<std::uint8_t>(in.reason));
  out.message(in.message.substr(0, 255));
  return out;
}

Reply from_wire(const msg::Reply& in) {
  Reply out;
  out.client_id = in.client_id().to_string();
  out.request_id = in.request_id();
  out.accepted = in.accepted();
  out.reason = static_cast<RejectReason>(in.reason());
  out.message = in.message().to_string();
  return out;
}

}  // namespace motion::dds
