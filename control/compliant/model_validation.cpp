#include "control/compliant/model_validation.hpp"

#include <cmath>
#include <complex>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace motion::control {

Multisine default_multisine(double period_s) {
  Multisine ms;
  const double nyquist = 0.5 / period_s;
  for (double f = 0.5; f <= 25.0 + 1e-9; f += 0.5) ms.frequencies_hz.push_back(f);
  for (double f = 26.0; f <= 0.8 * nyquist + 1e-9; f += 2.0) ms.frequencies_hz.push_back(f);
  return ms;
}

Eigen::MatrixXd multisine_signal(const Multisine& ms, int axis, int periods, double period_s, int axes) {
  const Eigen::Index per = std::lround(ms.record_s / period_s);
  const Eigen::Index n = per * (periods + 1);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(axes, n);
  const double count = static_cast<double>(ms.frequencies_hz.size());
  for (std::size_t i = 0; i < ms.frequencies_hz.size(); ++i) {
    const double f = ms.frequencies_hz[i];
    const double w = 2.0 * M_PI * f;
    const double a = std::min(ms.amplitude_m, ms.acceleration_m_s2 / (w * w));
    const double phase = -M_PI * static_cast<double>(i) * static_cast<double>(i + 1) / count;  // Schroeder
    for (Eigen::Index k = 0; k < n; ++k) x(axis, k) += a * std::sin(w * period_s * static_cast<double>(k) + phase);
  }
  return x;
}

std::vector<Eigen::MatrixXcd> measured_response(const Multisine& ms, const std::vector<Eigen::MatrixXd>& inputs,
                                                const std::vector<Eigen::MatrixXd>& outputs, int periods,
                                                double period_s) {
  using C = std::complex<double>;
  const Eigen::Index per = std::lround(ms.record_s / period_s);
  const int p = static_cast<int>(inputs.size());
  const Eigen::Index m = outputs.empty() ? 0 : outputs.front().rows();
  std::vector<Eigen::MatrixXcd> g(ms.frequencies_hz.size(), Eigen::MatrixXcd::Zero(m, p));
  for (int axis = 0; axis < p; ++axis) {
    const Eigen::MatrixXd& u = inputs[static_cast<std::size_t>(axis)];
    const Eigen::MatrixXd& y = outputs[static_cast<std::size_t>(axis)];
    const Eigen::Index first = per;  // skip the transient period
    const Eigen::Index n = per * periods;
    for (std::size_t i = 0; i < ms.frequencies_hz.size(); ++i) {
      const double w = 2.0 * M_PI * ms.frequencies_hz[i] * period_s;
      C ui = 0.0;
      Eigen::VectorXcd yi = Eigen::VectorXcd::Zero(m);
      for (Eigen::Index k = first; k < first + n; ++k) {
        const C e = std::exp(C(0.0, -w * static_cast<double>(k)));
        ui += (u(axis, k) - u(axis, 0)) * e;
        for (Eigen::Index o = 0; o < m; ++o) yi[o] += (y(o, k) - y(o, 0)) * e;
      }
      g[i].col(axis) = yi / ui;
    }
  }
  return g;
}

std::vector<double> relative_model_error(const ArxModel& model, const Multisine& ms,
                                         const std::vector<Eigen::MatrixXcd>& measured, double period_s) {
  std::vector<double> rho;
  for (std::size_t i = 0; i < ms.frequencies_hz.size(); ++i) {
    const Eigen::MatrixXcd model_g = model.frequency_response(ms.frequencies_hz[i], period_s);
    const Eigen::MatrixXcd e = Eigen::MatrixXcd::Identity(model_g.cols(), model_g.cols()) - model_g.inverse() * measured[i];
    rho.push_back(Eigen::JacobiSVD<Eigen::MatrixXcd>(e).singularValues()(0));
  }
  return rho;
}

double learning_cutoff_hz(const Multisine& ms, const std::vector<double>& rho, double contraction) {
  const double step = 1.0 / ms.record_s;
  const double top = ms.frequencies_hz.empty() ? 0.0 : ms.frequencies_hz.back();
  double best = 0.0;
  for (double fc = step; fc <= top; fc += step) {
    bool ok = true;
    for (std::size_t i = 0; i < rho.size() && ok; ++i) {
      const double r = ms.frequencies_hz[i] / fc;
      ok = rho[i] / (1.0 + r * r * r * r) <= contraction;
    }
    if (ok) best = fc;
  }
  return best;
}

double dominant_frequency_hz(const Eigen::RowVectorXd& signal, double period_s, double f_min_hz, double f_max_hz,
                             double step_hz) {
  using C = std::complex<double>;
  const double mean = signal.mean();
  double best = 0.0, best_f = 0.0;
  for (double f = f_min_hz; f <= f_max_hz + 1e-9; f += step_hz) {
    C acc = 0.0;
    for (Eigen::Index k = 0; k < signal.size(); ++k) {
      acc += (signal[k] - mean) * std::exp(C(0.0, -2.0 * M_PI * f * period_s * static_cast<double>(k)));
    }
    if (std::abs(acc) > best) {
      best = std::abs(acc);
      best_f = f;
    }
  }
  return best_f;
}

}  // namespace motion::control
