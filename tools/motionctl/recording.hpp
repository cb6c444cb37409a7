#pragma once

#include <string>
#include <vector>

#include "dds/telemetry_types.hpp"

namespace motion::motionctl {

/// Writes cycles as CSV, one row per cycle, the axes side by side:
/// cycle,t_s,<axis>_q,<axis>_qd,<axis>_tau,<axis>_ref,<axis>_ferr,<axis>_state per axis, then
/// <axis>_tau_meas per axis: the drive's torque reading (nan where the drive reports none), the
/// column `motion-ident fit --record` takes as the measured torque (<axis>_tau is the command).
/// Throws std::runtime_error if the file cannot be written.
void write_csv(const std::string& path, const std::vector<std::string>& axis_names,
               const std::vector<dds::CycleTelemetry>& cycles);

/// Plots a CSV written by write_csv with gnuplot into a PNG: tracking (reference and position)
/// on top, following error below, against time. Throws std::runtime_error with gnuplot's
/// message if it fails.
void plot_csv(const std::string& csv, const std::string& png);

}  // namespace motion::motionctl
