#pragma once

#include <random>

#include "control/plants/plant.hpp"

namespace motion::sim {

/// What the world adds to the drive torques before they reach the rigid plant.
struct Disturbance {
  control::JointVector bias_nm;          ///< constant torque per joint
  control::JointVector noise_sigma_nm;   ///< Gaussian torque noise per joint, redrawn every cycle
  /// Velocity coupling: joint i receives coupling_gain[i] · q̇[coupling_source[i]] (N m s/rad).
  int coupling_source[control::kMaxJoints] = {-1, -1, -1, -1, -1, -1, -1, -1};
  control::JointVector coupling_gain;
};

/// A plant whose applied torque is τ + bias + noise + coupling(q̇), the noise drawn once per
/// control cycle (held over the substeps) from a seeded generator.
class DisturbedPlant {
 public:
  DisturbedPlant(control::Plant& plant, const Disturbance& disturbance, unsigned long seed);

  /// One control cycle of `dt_s` split into `substeps` RK4 steps under the held torque.
  void cycle(double dt_s, int substeps, const control::JointVector& tau_nm);
  const control::Plant& plant() const noexcept { return plant_; }

 private:
  control::Plant& plant_;
  Disturbance d_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  control::JointVector applied_;
};

}  // namespace motion::sim
