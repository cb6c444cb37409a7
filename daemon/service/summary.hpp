#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rt/bus_diagnostics.hpp"
#include "rt/cycle_stats.hpp"

namespace motion::daemon {

struct AxisSummary {
  std::string name;
  std::string group;
  double rms_error_rad = 0.0;
};

/// One bus's link figures at the end of the run.
struct BusSummary {
  std::string name;
  std::string backend;
  rt::BusDiagnostics figures;
};

/// What a run did, for the exit report and --stats-json.
struct RunSummary {
  rt::Nanos period_ns = 0;
  rt::StatsSummary stats;
  std::vector<AxisSummary> axes;
  std::vector<BusSummary> buses;
  std::uint64_t samples_dropped = 0;
  std::uint64_t events_dropped = 0;
  std::uint64_t faults = 0;
  double max_following_error_rad = 0.0;
};

/// Multi-line human summary (µs figures).
std::string format_summary(const RunSummary& s);
/// The JSON document: cycles, overruns, period_ns, wake_latency_ns{p50,p99,max},
/// compute_ns{p50,p99,max}, phases_ns, axes[{name, rms_error_rad}], drops, buses[{name, backend,
/// frames…, slaves[{state, code}], dc_phase_error_ns{count, mean, min, max, p01, p50, p99, abs_p99,
/// abs_max}}] (bus_json).
nlohmann::json summary_json(const RunSummary& s);
/// One bus's figures as in summary_json.
nlohmann::json bus_json(const BusSummary& b);

}  // namespace motion::daemon
