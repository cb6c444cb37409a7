#include "control/identification/fourier_excitation.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motion::ident {

double FourierExcitation::base_frequency_rad_s() const noexcept { return 2.0 * std::numbers::pi / period_s; }

void FourierExcitation::sample(double t, control::JointVector& q, control::JointVector& qd,
                               control::JointVector& qdd) const noexcept {
  const Eigen::Index n = dof();
  const double w = base_frequency_rad_s();
  q = offset_rad;
  qd.setZero(n);
  qdd.setZero(n);
  for (int l = 1; l <= harmonics(); ++l) {
    const double wl = w * l;
    const double s = std::sin(wl * t), c = std::cos(wl * t);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double aj = a(j, l - 1), bj = b(j, l - 1);
      q[j] += (aj * s - bj * c) / wl;
      qd[j] += aj * c + bj * s;
      qdd[j] += wl * (bj * c - aj * s);
    }
  }
}

void FourierExcitation::make_rest_at_start() noexcept {
  // q̇(0) = Σ a_l and q̈(0) = ω Σ l b_l: the last harmonic cancels the others.
  const int last = harmonics();
  for (Eigen::Index j = 0; j < dof(); ++j) {
    double sum_a = 0.0, sum_lb = 0.0;
    for (int l = 1; l < last; ++l) {
      sum_a += a(j, l - 1);
      sum_lb += l * b(j, l - 1);
    }
    a(j, last - 1) = -sum_a;
    b(j, last - 1) = -sum_lb / last;
  }
}

control::FourierSeries FourierExcitation::series() const {
  if (dof() < 1 || dof() > control::kMaxJoints || harmonics() < 1 || harmonics() > control::kMaxHarmonics) {
    throw std::invalid_argument("excitation: the cycle plays 1.." + std::to_string(control::kMaxJoints) + " joints and 1.." +
                                std::to_string(control::kMaxHarmonics) + " harmonics");
  }
  control::FourierSeries s;
  s.period_s = period_s;
  s.dof = static_cast<std::uint8_t>(dof());
  s.harmonics = static_cast<std::uint8_t>(harmonics());
  for (Eigen::Index j = 0; j < dof(); ++j) {
    const auto jj = static_cast<std::size_t>(j);
    s.offset_rad[jj] = offset_rad[j];
    for (int l = 0; l < harmonics(); ++l) {
      s.a[jj][static_cast<std::size_t>(l)] = a(j, l);
      s.b[jj][static_cast<std::size_t>(l)] = b(j, l);
    }
  }
  return s;
}

}  // namespace motion::ident
