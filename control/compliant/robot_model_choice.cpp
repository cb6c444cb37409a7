#include "control/compliant/robot_model_choice.hpp"

#include <cstdio>

namespace motion::control {

RobotModelChoice choose_robot_model(const std::vector<IoRecord>& chirp, int nb, int max_na, bool per_axis_fir,
                                    const Multisine& ms, const std::vector<Eigen::MatrixXcd>& measured,
                                    double contraction, double period_s) {
  RobotModelChoice out;
  if (chirp.empty()) return out;
  const Eigen::Index axes = chirp.front().input.rows();
  const Eigen::MatrixXd unit = Eigen::MatrixXd::Identity(axes, axes);
  for (int na = -1; na <= max_na; ++na) {
    RobotModelCandidate c;
    c.na = na;
    c.fit = na < 0 ? (per_axis_fir ? fit_fir_per_axis(chirp, nb) : fit_fir(chirp, nb, unit)) : fit_iir(chirp, na, nb, unit);
    if (c.fit.model) {
      const std::vector<double> rho = relative_model_error(*c.fit.model, ms, measured, period_s);
      c.cutoff_hz = learning_cutoff_hz(ms, rho, contraction);
      for (std::size_t i = 0; i < rho.size() && c.first_divergent_hz < 0.0; ++i) {
        if (rho[i] >= 1.0) c.first_divergent_hz = ms.frequencies_hz[i];
      }
    }
    out.candidates.push_back(std::move(c));
    if (out.candidates.back().cutoff_hz > out.candidates[out.chosen].cutoff_hz) out.chosen = out.candidates.size() - 1;
  }
  return out;
}

std::vector<std::string> RobotModelChoice::describe() const {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const RobotModelCandidate& c = candidates[i];
    char line[256];
    char order[32];
    if (c.na < 0) {
      std::snprintf(order, sizeof order, "FIR");
    } else {
      std::snprintf(order, sizeof order, "ARX n_a = %d", c.na);
    }
    std::snprintf(line, sizeof line, "  %s: %s; rho first reaches 1 at %.1f Hz, learning band %.1f Hz%s", order,
                  c.fit.describe().c_str(), c.first_divergent_hz, c.cutoff_hz, ok() && i == chosen ? " (chosen)" : "");
    lines.emplace_back(line);
  }
  return lines;
}

}  // namespace motion::control
