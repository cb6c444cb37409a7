#pragma once

#include <CLI/CLI.hpp>

/// `motion-sim compliant`: force control through a compliant sensor and the hierarchical,
/// adaptive feedforward on the gantry (control/compliant/), as a TSV or Markdown table of
/// experiment, iteration, metric and value; the claims are computed from the runs and the tool
/// exits 2 if one fails. `--plot DIR` writes the displacement and error before and after
/// adaptation; `--save FILE` the learned feedforward a group can load.
void add_compliant_command(CLI::App& app);
