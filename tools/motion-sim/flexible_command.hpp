#pragma once

#include <CLI/CLI.hpp>

/// `motion-sim flexible`: the elastic-joint comparative study (five laws and the rigid baseline
/// over a list of stiffnesses), as a TSV or Markdown table, optional gnuplot PNGs.
void add_flexible_command(CLI::App& app);
