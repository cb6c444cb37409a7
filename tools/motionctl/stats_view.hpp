#pragma once

#include <nlohmann/json.hpp>

#include "dds/telemetry_types.hpp"

namespace motion::motionctl {

/// motiond/stats as `motionctl stats --json` prints it: the loop's figures and one block per bus.
nlohmann::json stats_json(const dds::StatsSample& s);
/// One bus's block: frames, working counters, slaves' states (named for EtherCAT), and the DC
/// phase error (mean, p01, p50, p99, |p99|, |max|, ns) when the bus has distributed clocks.
nlohmann::json bus_json(const dds::BusDiagnosticsSample& b);
/// The human form of stats_json.
void print_stats(const dds::StatsSample& s);
/// One line per bus that reports, for `motionctl status`.
void print_bus_lines(const dds::StatsSample& s);

}  // namespace motion::motionctl
