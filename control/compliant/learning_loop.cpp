#include "control/compliant/learning_loop.hpp"

#include <cmath>
#include <limits>

namespace motion::control {

double rms(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : std::sqrt(m.squaredNorm() / static_cast<double>(m.size()));
}

std::vector<LearningStep> learn_command(const ArxModel& model, const Eigen::MatrixXd& target,
                                        const Eigen::MatrixXd& initial_command, int iterations, const TestRun& run,
                                        const CorrectionOptions& options, const QFilter& q) {
  std::vector<LearningStep> steps;
  Eigen::MatrixXd command = initial_command;
  for (int it = 0; it <= iterations; ++it) {
    LearningStep step;
    step.command = command;
    step.response = run(command);
    const Eigen::MatrixXd error = target - step.response;
    step.error_rms = rms(error);
    if (it < iterations) {
      step.correction = correct_command(model, error, options);
      if (!step.correction.ok) {
        steps.push_back(std::move(step));
        break;
      }
      command = q.apply(command + step.correction.delta);
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

std::size_t least_error_step(const std::vector<LearningStep>& steps) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < steps.size(); ++j) {
    if (steps[j].error_rms < steps[best].error_rms) best = j;
  }
  return best;
}

FilterLearning learn_preview_filter(const ArxModel& model, const std::vector<Eigen::MatrixXd>& desired, int past,
                                    int future, int iterations, const TestRun& run, const CorrectionOptions& options,
                                    double max_condition, const QFilter& q, bool per_axis) {
  FilterLearning out;
  PreviewFilter filter = PreviewFilter::identity(model.inputs(), past, future);
  out.filter = filter;
  for (int it = 0; it <= iterations; ++it) {
    FilterLearningStep step;
    step.filter = filter;
    std::vector<FilterRecord> records;
    for (const Eigen::MatrixXd& q_d : desired) {
      const Eigen::MatrixXd command = filter.apply(q_d);
      const Eigen::MatrixXd error = model.selection * q_d - run(command);
      step.error_rms.push_back(rms(error));
      const Correction c = correct_command(model, error, options);
      if (!c.ok) {
        out.steps.push_back(std::move(step));
        return out;
      }
      records.push_back({q_d, command + q.apply(c.delta)});
    }
    if (it == iterations) {
      out.steps.push_back(std::move(step));
      break;
    }
    step.next = per_axis ? fit_preview_filter_per_axis(records, past, future, max_condition)
                         : fit_preview_filter(records, past, future, max_condition);
    const bool refused = !step.next.filter.has_value();
    if (!refused) filter = *step.next.filter;
    out.steps.push_back(std::move(step));
    if (refused) return out;
  }
  // Each step's filter was run on every trajectory: keep the one that tracked best. Without a
  // learning filter the regression can overshoot once the model's error dominates what is
  // left, and a measured run is the only judge that does not share the model's error.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < out.steps.size(); ++j) {
    double total = 0.0;
    for (double e : out.steps[j].error_rms) total += e * e;
    if (total < best) {
      best = total;
      out.filter = out.steps[j].filter;
      out.kept_step = static_cast<int>(j);
    }
  }
  out.ok = true;
  return out;
}

}  // namespace motion::control
