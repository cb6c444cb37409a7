#pragma once

#include <string>
#include <vector>

#include "control/compliant/model_fit.hpp"
#include "control/compliant/model_validation.hpp"

namespace motion::control {

/// The robot level's model, its order chosen by where it is right. Candidates: the FIR model of
/// the reference scheme (no output terms, ArxModel::na() = −1; per axis when `per_axis_fir`, else
/// with matrix taps) and ARX models with matrix coefficients A_0 … A_na, n_a = 0 … `max_na`, all
/// with n_b input taps, fitted from the same chirp. Each is judged on the same measured multisine response by the band it leaves the
/// learning (learning_cutoff_hz of its ρ): the widest band wins, ties to the lower order. A
/// lightly damped mode within the servo's band (a tool ringing on a light wrist) lasts far longer
/// than n_b taps; a few output terms hold it, and the band then says so. Set-up code.
struct RobotModelCandidate {
  int na = -1;  ///< −1: the FIR model
  ModelFit fit;
  double first_divergent_hz = -1.0;  ///< where ρ first reaches 1 (−1: nowhere measured)
  double cutoff_hz = 0.0;            ///< the learning band it leaves (0: none, or refused)
};

struct RobotModelChoice {
  std::vector<RobotModelCandidate> candidates;
  std::size_t chosen = 0;  ///< index into candidates; meaningful when ok()
  bool ok() const { return chosen < candidates.size() && candidates[chosen].cutoff_hz > 0.0; }
  const RobotModelCandidate& best() const { return candidates[chosen]; }
  std::vector<std::string> describe() const;  ///< a line per candidate, the chosen one marked
};

RobotModelChoice choose_robot_model(const std::vector<IoRecord>& chirp, int nb, int max_na, bool per_axis_fir,
                                    const Multisine& ms, const std::vector<Eigen::MatrixXcd>& measured,
                                    double contraction, double period_s);

}  // namespace motion::control
