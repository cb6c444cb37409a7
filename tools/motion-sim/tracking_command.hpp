#pragma once

#include <CLI/CLI.hpp>

/// `motion-sim tracking`: PID, computed torque, robust and adaptive CTC on the rigid 2-link arm
/// under the delta report's conditions; the physics claims are computed from the runs and the
/// tool exits 2 if one fails.
void add_tracking_command(CLI::App& app);
