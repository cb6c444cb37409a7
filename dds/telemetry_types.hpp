#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "rt/bus_diagnostics.hpp"
#include "rt/capacities.hpp"
#include "rt/cycle_stats.hpp"
#include "rt/time.hpp"

namespace motion::dds {

/// Most axes one group (one process image) has.
inline constexpr std::size_t kMaxAxes = rt::kMaxAxes;

/// The axis group's state as the daemon reports it and as command validation checks it.
enum class GroupState : std::uint8_t {
  kDisabled = 0,   ///< power stage off, no motion accepted
  kEnabling = 1,   ///< CiA 402 enable sequence running
  kEnabled = 2,    ///< holding position, ready for motion
  kMoving = 3,     ///< a move, trajectory or jog is running
  kStopping = 4,   ///< quick stop / group stop ramp
  kFault = 5,      ///< latched fault; only fault-reset leaves it
};
inline constexpr std::uint8_t kGroupStateCount = 6;

const char* group_state_name(GroupState state) noexcept;

/// One axis in one cycle: what the RT side measured and commanded.
struct AxisTelemetry {
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
  double torque_nm = 0.0;
  double reference_rad = 0.0;
  double following_error_rad = 0.0;  ///< reference − position
  std::uint16_t statusword = 0;      ///< CiA 402 6041h
  std::uint8_t drive_state = 0;      ///< drivers::cia402::DriveState
  std::int8_t mode = 0;              ///< drivers::OperatingMode (6061h)
  /// The drive's torque reading at the joint (N m); NaN where the drive reports none.
  double torque_measured_nm = std::numeric_limits<double>::quiet_NaN();
};

/// Every axis of one cycle. Trivially copyable, so the RT side can push it through an SPSC
/// queue as it is.
struct CycleTelemetry {
  std::uint64_t cycle = 0;    ///< k
  rt::Nanos t_k = 0;          ///< nominal time t0 + k·T
  rt::Nanos measured = 0;     ///< when the feedback was taken
  GroupState group_state = GroupState::kDisabled;
  std::uint8_t axis_count = 0;
  std::array<AxisTelemetry, kMaxAxes> axes{};
  /// The tool centre point (m, the robot's base frame): forward kinematics of the measured
  /// joints. Only a group whose robot has kinematics has one; else invalid and NaN.
  bool tcp_valid = false;
  std::array<double, 3> tcp_m{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::quiet_NaN()};
  /// The tool's orientation, a unit quaternion (w, x, y, z); NaN when tcp_valid is false.
  std::array<double, 4> tcp_quaternion{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  /// An interaction law (impedance or compliant_force) is in use: its measured wrench (fx, fy, fz N; tx, ty, tz N m; base axes,
  /// about the tool point) and force targets (x, y, z; NaN where position-controlled).
  bool impedance = false;
  std::array<double, 6> wrench{};
  std::array<double, 3> force_target_n{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN()};
};

struct AxisGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double kaw = 0.0;  ///< back-calculation gain (1/s)
};

/// Where the last identify command's run is (motionctl identify shows it).
enum class IdentificationPhase : std::uint8_t {
  kNone = 0,       ///< no identify command since start
  kDesigning = 1,  ///< the excitation is being designed for the group's model
  kExciting = 2,   ///< the group plays it; every cycle is recorded
  kFitting = 3,    ///< least squares and the consistent model
  kDone = 4,       ///< the URDF is written
  kFailed = 5,     ///< stopped, faulted or refused by the fit; nothing written; the message says why
};
inline constexpr std::uint8_t kIdentificationPhaseCount = 6;

const char* identification_phase_name(IdentificationPhase phase) noexcept;

struct IdentificationStatus {
  std::uint64_t request_id = 0;  ///< the identify command's; 0 = none since start
  IdentificationPhase phase = IdentificationPhase::kNone;
  double progress = 0.0;         ///< exciting: fraction of the excitation's cycles recorded
  std::string path;
  std::string message;           ///< failed: the reason; done: what was written
  double condition_number = 0.0;  ///< of the recorded run's column-scaled base regressor
  std::vector<double> r_squared;  ///< per joint, recorded against the identified model's torque

  bool finished() const noexcept { return phase == IdentificationPhase::kDone || phase == IdentificationPhase::kFailed; }
};

/// Drop counters the daemon owns (its RT queues). Cumulative since start.
struct QueueDrops {
  std::uint64_t state = 0;    ///< CycleTelemetry the RT side could not push
  std::uint64_t event = 0;    ///< events the RT side could not push
  std::uint64_t command = 0;  ///< accepted commands that found the RT command queue full
};

/// One bus's link figures for motiond/stats.
struct BusReport {
  std::string name;
  std::string backend;  ///< the config's word
  rt::BusDiagnostics figures;
};

/// What the daemon hands the publisher about once a second. Copied out of the RT side (e.g.
/// through rt::LatestValue); big (five histograms), so it is passed by reference.
struct StatsReport {
  rt::Nanos stamp = 0;
  rt::Nanos period = 0;
  rt::CycleStats loop;
  QueueDrops drops;
  std::string config_hash;
  std::string version;
  std::string law;
  GroupState group_state = GroupState::kDisabled;
  std::vector<AxisGains> gains;  ///< one per axis, group order
  std::vector<BusReport> buses;  ///< one per bus, config order (sized once, at set-up)
  IdentificationStatus identification;
};

/// A histogram as a subscriber sees it.
struct HistogramSummary {
  rt::Nanos bin_ns = 0;
  std::uint64_t count = 0;
  rt::Nanos min = 0, max = 0, p50 = 0, p99 = 0;
  double mean = 0.0;
  std::uint64_t overflow = 0;
  std::uint32_t first_bin = 0;
  std::vector<std::uint64_t> counts;  ///< bins first_bin, first_bin + 1, ...
};

/// A signed histogram (the DC phase error) as a subscriber sees it: counts[i] is bin
/// first_bin + i, holding [(first_bin + i)·bin_ns, (first_bin + i + 1)·bin_ns).
struct SignedHistogramSummary {
  rt::Nanos bin_ns = 0;
  std::uint64_t count = 0;
  rt::Nanos min = 0, max = 0, p01 = 0, p50 = 0, p99 = 0, abs_p99 = 0, abs_max = 0;
  double mean = 0.0;
  std::uint64_t underflow = 0, overflow = 0;
  std::int32_t first_bin = 0;
  std::vector<std::uint64_t> counts;
};

/// One bus's block of motiond/stats as a subscriber sees it.
struct BusDiagnosticsSample {
  std::string name, backend;
  bool reported = false;
  std::uint64_t frames_sent = 0, frames_received = 0, frames_lost = 0, bad_frames = 0, wkc_errors = 0;
  std::uint32_t max_lost_in_row = 0;
  std::uint64_t dc_lock_restarts = 0;
  std::vector<std::uint16_t> slave_state, slave_state_code;
  bool dc = false;
  double dc_rate_ppm = 0.0, dc_last_ns = 0.0;
  SignedHistogramSummary dc_phase_error;
};

/// motiond/stats as a subscriber sees it.
struct StatsSample {
  rt::Nanos stamp = 0;
  rt::Nanos period = 0;
  std::uint64_t cycles = 0, overruns = 0, max_consecutive_overruns = 0, skipped_cycles = 0;
  HistogramSummary wake_latency, compute;
  std::vector<HistogramSummary> phases;
  QueueDrops queue_drops;
  std::uint64_t state_write_drops = 0, event_write_drops = 0;
  std::uint64_t commands_received = 0, commands_rejected = 0, commands_lost = 0;
  std::string config_hash, version, dds_version, law;
  GroupState group_state = GroupState::kDisabled;
  std::vector<std::string> axis_names;
  std::vector<AxisGains> gains;
  std::vector<BusDiagnosticsSample> buses;
  IdentificationStatus identification;
};

/// motiond/state as a subscriber sees it: consecutive (or decimated) cycles.
struct StateSample {
  std::uint64_t batch_sequence = 0;
  GroupState group_state = GroupState::kDisabled;
  rt::Nanos period = 0;
  std::vector<std::string> axis_names;
  std::uint64_t dropped_cycles = 0;
  std::vector<CycleTelemetry> cycles;
};

}  // namespace motion::dds

namespace motion::dds {

/// The command side's counters, cumulative since start.
struct CommandCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
  std::uint64_t lost = 0;  ///< gaps in clients' sequence numbers (overwritten or never arrived)
};

/// The publisher's own counters, cumulative since start.
struct PublisherCounters {
  std::uint64_t cycles_seen = 0;        ///< publish_cycle calls
  std::uint64_t cycle_gaps = 0;         ///< cycles missing between consecutive calls (RT-side drops)
  std::uint64_t state_batches = 0;      ///< motiond/state messages written
  std::uint64_t state_write_drops = 0;  ///< batches Fast DDS refused
  std::uint64_t events = 0;
  std::uint64_t event_write_drops = 0;
  std::uint64_t joint_states = 0;
  std::uint64_t joint_state_write_drops = 0;
  std::uint64_t stats = 0;
};

}  // namespace motion::dds
