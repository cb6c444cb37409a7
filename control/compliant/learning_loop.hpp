#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "control/compliant/arx_model.hpp"
#include "control/compliant/command_correction.hpp"
#include "control/compliant/preview_filter.hpp"
#include "control/compliant/q_filter.hpp"

namespace motion::control {

/// One test run on the robot: a command sequence in (p×N), the measured response out (m×N).
/// The caller's closure may record anything else it wants to judge the run by.
using TestRun = std::function<Eigen::MatrixXd(const Eigen::MatrixXd& command)>;

/// One iteration of learning a command: the command run and what it gave.
struct LearningStep {
  Eigen::MatrixXd command;
  Eigen::MatrixXd response;
  double error_rms = 0.0;  ///< RMS of target − response over every sample and output
  Correction correction;   ///< the Δ computed from this run (applied to the next)
};

/// The end-effector level's iteration: run the command, Δ from eq. 7 on the measured error,
/// command ← Q(command + Δ), run again — `iterations` corrections after the first run, so the
/// result holds iterations + 1 runs (index 0 is the initial command's). Q (default: none)
/// keeps the learning to the band where the model is right (control/compliant/q_filter.hpp).
/// Stops early, with the runs so far, if a correction fails. Set-up code.
std::vector<LearningStep> learn_command(const ArxModel& model, const Eigen::MatrixXd& target,
                                        const Eigen::MatrixXd& initial_command, int iterations, const TestRun& run,
                                        const CorrectionOptions& options, const QFilter& q = QFilter{});

/// The step to keep from a learning run: the one whose command gave the least measured error
/// (the first of equals). A learning that diverges keeps what it started from instead of its
/// last, worst command; one that converges keeps its last. Index 0 for an empty run.
std::size_t least_error_step(const std::vector<LearningStep>& steps);

/// One iteration of learning the robot level's preview filter.
struct FilterLearningStep {
  PreviewFilter filter;            ///< the filter these runs used
  std::vector<double> error_rms;   ///< per training trajectory
  FilterFit next;                  ///< the filter regressed from these runs' optimised commands
};

struct FilterLearning {
  std::vector<FilterLearningStep> steps;
  /// When ok: of the filters run, the one whose runs tracked best (least Σ error_rms² over the
  /// trajectories); otherwise the identity.
  PreviewFilter filter;
  int kept_step = 0;        ///< the step whose filter that is
  bool ok = false;          ///< false: a regression was refused (see steps.back().next)
};

/// The robot level's iteration (the reference scheme's second level): each desired trajectory q_d runs
/// through the current filter, Δ from eq. 7 on the FIR model gives the command that would have
/// tracked q_d without delay, and the filter (eq. 5: `past` = 0, `future` = n) is regressed
/// anew from every trajectory's (q_d, q_c + Q Δ). `iterations` regressions after the identity
/// filter's runs. Q (default: none) keeps each correction to the band where the model is
/// right, as in learn_command(). `per_axis`: each regression is fit_preview_filter_per_axis()
/// (diagonal gains). Set-up code.
FilterLearning learn_preview_filter(const ArxModel& model, const std::vector<Eigen::MatrixXd>& desired, int past,
                                    int future, int iterations, const TestRun& run, const CorrectionOptions& options,
                                    double max_condition = kDefaultMaxCondition, const QFilter& q = QFilter{},
                                    bool per_axis = false);

/// RMS over every entry of a matrix (0 for an empty one).
double rms(const Eigen::MatrixXd& m);

}  // namespace motion::control
