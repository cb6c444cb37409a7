#include "tools/motion-sim/disturbed_plant.hpp"

namespace motion::sim {

DisturbedPlant::DisturbedPlant(control::Plant& plant, const Disturbance& disturbance, unsigned long seed)
    : plant_(plant), d_(disturbance), rng_(seed) {
  const Eigen::Index n = plant.dof();
  if (d_.bias_nm.size() != n) d_.bias_nm.setZero(n);
  if (d_.noise_sigma_nm.size() != n) d_.noise_sigma_nm.setZero(n);
  if (d_.coupling_gain.size() != n) d_.coupling_gain.setZero(n);
  applied_.setZero(n);
}

void DisturbedPlant::cycle(double dt, int substeps, const control::JointVector& tau) {
  const Eigen::Index n = plant_.dof();
  control::JointVector noise(n);
  for (Eigen::Index i = 0; i < n; ++i) noise[i] = d_.noise_sigma_nm[i] * normal_(rng_);
  const double h = dt / substeps;
  for (int s = 0; s < substeps; ++s) {
    applied_ = tau + d_.bias_nm + noise;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int src = d_.coupling_source[i];
      if (src >= 0) applied_[i] += d_.coupling_gain[i] * plant_.velocity()[src];
    }
    plant_.step(h, applied_);
  }
}

}  // namespace motion::sim
