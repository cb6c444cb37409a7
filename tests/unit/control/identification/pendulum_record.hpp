#pragma once

// A single joint (a pendulum with friction) recorded through a zero-order hold at 1 kHz along a
// three-harmonic series: the identification tests' smallest arm with a known truth.

#include <cstdint>
#include <random>

#include "control/identification/fourier_excitation.hpp"
#include "control/identification/recording.hpp"
#include "control/models/chain_model.hpp"
#include "control/models/rnea.hpp"

namespace motion::ident::testing {

inline control::ChainModel pendulum_model() {
  control::ChainJointSpec s;
  s.name = "j1";
  s.link_name = "l1";
  s.axis = control::Vec3::UnitY();
  s.link.mass_kg = 2.0;
  s.link.com_m = control::Vec3(0.3, 0.0, 0.0);
  s.link.inertia_kgm2 = control::Mat3::Identity() * 0.02;
  s.friction.coulomb_nm = 0.4;
  s.friction.static_nm = 0.4;
  s.friction.viscous_nm_s = 0.3;
  return control::ChainModel("pendulum", {s}, control::Vec3(0.0, 0.0, -9.81));
}

/// `model`'s exact torque along the series, plus white noise of `noise_nm` (seeded); row k's
/// torque is the one that acts around t_k (measured timing: half a cycle earlier, as a
/// zero-order hold reports it). `first_cycle` numbers the rows.
inline Recording pendulum_record(const control::ChainModel& model, double seconds, double amplitude = 1.0,
                                 double noise_nm = 0.0, std::uint64_t seed = 1, std::uint64_t first_cycle = 100) {
  FourierExcitation e;
  e.period_s = 4.0;
  e.a = Eigen::MatrixXd(1, 3);
  e.b = Eigen::MatrixXd(1, 3);
  e.a << 1.0, -0.5, 0.3;
  e.b << 0.4, 0.2, -0.6;
  e.a *= amplitude;
  e.b *= amplitude;
  e.offset_rad = control::JointVector::Zero(1);
  e.make_rest_at_start();
  Recording r;
  r.joints = {"j1"};
  r.period_s = 1e-3;
  const auto rows = static_cast<Eigen::Index>(seconds / r.period_s);
  r.position_rad.resize(rows, 1);
  r.torque_nm.resize(rows, 1);
  control::ChainData data(model);
  control::JointVector q, qd, qdd, tau;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const double t = static_cast<double>(k) * r.period_s;
    e.sample(t, q, qd, qdd);
    r.position_rad(k, 0) = q[0];
    e.sample(t - 0.5 * r.period_s, q, qd, qdd);
    control::rnea(model, data, q, qd, qdd, tau);
    r.torque_nm(k, 0) = tau[0] + model.spec(0).friction.torque(qd[0]) + (noise_nm > 0.0 ? noise_nm * unit(rng) : 0.0);
    r.cycle.push_back(static_cast<std::uint64_t>(k) + first_cycle);
    r.enabled.push_back(true);
  }
  r.torque_timing = TorqueTiming::kMeasured;
  return r;
}

}  // namespace motion::ident::testing
