#include "control/compliant/preview_filter.hpp"

#include <algorithm>

namespace motion::control {

namespace {

Eigen::Index clamp_index(Eigen::Index k, Eigen::Index n) { return std::clamp<Eigen::Index>(k, 0, n - 1); }

/// Tap i (−n₁ … n₂, not 0) to its slot in `gain`.
int slot(int i, int past) { return i < 0 ? i + past : i + past - 1; }

}  // namespace

PreviewFilter PreviewFilter::identity(Eigen::Index p, int past, int future) {
  PreviewFilter f;
  f.past = past;
  f.future = future;
  f.gain.assign(static_cast<std::size_t>(past + future), Eigen::MatrixXd::Zero(p, p));
  return f;
}

Eigen::MatrixXd PreviewFilter::apply(const Eigen::MatrixXd& x_t) const {
  const Eigen::Index n = x_t.cols();
  Eigen::MatrixXd out = x_t;
  if (gain.empty() || n == 0) return out;
  for (Eigen::Index k = 0; k < n; ++k) {
    for (int i = -past; i <= future; ++i) {
      if (i == 0) continue;
      out.col(k) += gain[slot(i, past)] * (x_t.col(clamp_index(k + i, n)) - x_t.col(k));
    }
  }
  return out;
}

void PreviewFilter::apply_window(const Eigen::Ref<const Eigen::MatrixXd>& window, JointVector& out) const noexcept {
  const Eigen::Index p = window.rows();
  const auto now = window.col(past);
  out = now;
  for (int i = -past; i <= future; ++i) {
    if (i == 0) continue;
    const Eigen::MatrixXd& k = gain[slot(i, past)];
    for (Eigen::Index r = 0; r < p; ++r) {
      double s = 0.0;
      for (Eigen::Index c = 0; c < p; ++c) s += k(r, c) * (window(c, past + i) - now[c]);
      out[r] += s;
    }
  }
}

std::string FilterFit::describe() const { return motion::control::describe(status, condition_number, max_condition); }

FilterFit fit_preview_filter_per_axis(const std::vector<FilterRecord>& records, int past, int future,
                                      double max_condition) {
  FilterFit out;
  out.max_condition = max_condition;
  if (records.empty()) return out;
  const Eigen::Index p = records.front().desired.rows();
  PreviewFilter f = PreviewFilter::identity(p, past, future);
  double residual_squares = 0.0;
  for (Eigen::Index a = 0; a < p; ++a) {
    std::vector<FilterRecord> own;
    for (const FilterRecord& r : records) {
      if (r.desired.rows() != p || r.command.rows() != p) return out;
      own.push_back({r.desired.row(a), r.command.row(a)});
    }
    const FilterFit fa = fit_preview_filter(own, past, future, max_condition);
    out.condition_number = std::max(out.condition_number, fa.condition_number);
    out.status = fa.status;
    if (!fa.filter) return out;
    for (std::size_t s = 0; s < f.gain.size(); ++s) f.gain[s](a, a) = fa.filter->gain[s](0, 0);
    residual_squares += fa.rms_residual * fa.rms_residual;
  }
  out.rms_residual = std::sqrt(residual_squares / static_cast<double>(p));
  out.filter = std::move(f);
  return out;
}

FilterFit fit_preview_filter(const std::vector<FilterRecord>& records, int past, int future, double max_condition) {
  FilterFit out;
  out.max_condition = max_condition;
  if (records.empty() || past < 0 || future < 0 || past + future == 0) return out;
  const Eigen::Index p = records.front().desired.rows();
  Eigen::Index rows = 0;
  for (const FilterRecord& r : records) {
    if (r.desired.rows() != p || r.command.rows() != p || r.desired.cols() != r.command.cols()) return out;
    rows += r.desired.cols();
  }
  const int taps = past + future;
  Eigen::MatrixXd phi(rows, p * taps);
  Eigen::MatrixXd target(rows, p);
  Eigen::Index row = 0;
  for (const FilterRecord& r : records) {
    const Eigen::Index n = r.desired.cols();
    for (Eigen::Index k = 0; k < n; ++k, ++row) {
      for (int i = -past; i <= future; ++i) {
        if (i == 0) continue;
        phi.block(row, p * slot(i, past), 1, p) = (r.desired.col(clamp_index(k + i, n)) - r.desired.col(k)).transpose();
      }
      target.row(row) = (r.command.col(k) - r.desired.col(k)).transpose();
    }
  }
  const LeastSquaresSolution ls = solve_least_squares(phi, target, max_condition);
  out.status = ls.status;
  out.condition_number = ls.condition_number;
  if (ls.status != FitStatus::kOk) return out;
  out.rms_residual = ls.rms_residual;
  PreviewFilter f;
  f.past = past;
  f.future = future;
  for (int s = 0; s < taps; ++s) f.gain.push_back(ls.theta.block(p * s, 0, p, p).transpose());
  out.filter = std::move(f);
  return out;
}

}  // namespace motion::control
