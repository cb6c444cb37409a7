#pragma once

#include <CLI/CLI.hpp>

/// `motion-sim delta`: PID, computed torque, robust and adaptive CTC on the delta-3 tracing the
/// report's circle under its conditions; the physics claims are computed from the runs and
/// the tool exits 2 if one fails.
void add_delta_command(CLI::App& app);
