#pragma once

#include <CLI/CLI.hpp>

/// `motion-sim impedance`: the Cartesian impedance law on the UR5-like arm — a free-space step,
/// a contact with a table, and the force loop; the table's checks are computed from the runs
/// and the tool exits 2 if one fails.
void add_impedance_command(CLI::App& app);
