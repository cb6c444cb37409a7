#include "control/plants/contact_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace motion::control {

ContactPlant::ContactPlant(std::unique_ptr<Plant> plant, std::unique_ptr<Kinematics> tool, Environment environment,
                           double max_step_s)
    : plant_(std::move(plant)), tool_(std::move(tool)), environment_(std::move(environment)), max_step_s_(max_step_s) {
  if (!plant_ || !tool_) throw std::invalid_argument("contact plant: needs a plant and the kinematics of its tool");
  if (plant_->dof() != tool_->dof()) {
    throw std::invalid_argument("contact plant: the plant has " + std::to_string(plant_->dof()) +
                                " joints, the tool kinematics " + std::to_string(tool_->dof()));
  }
  if (!(std::isfinite(max_step_s_) && max_step_s_ > 0.0)) {
    throw std::invalid_argument("contact plant: max_step_s must be > 0");
  }
  j_.setZero(tool_->task_dim(), plant_->dof());
  tau_.setZero(plant_->dof());
  evaluate_contact();
}

void ContactPlant::evaluate_contact() noexcept {
  contact_ = EnvironmentContact{};
  const JointVector& q = plant_->position();
  if (tool_->forward(q, pose_) != KinematicsStatus::kOk || tool_->jacobian(q, j_) != KinematicsStatus::kOk) return;
  const Vec3 velocity = j_.topRows<3>() * plant_->velocity();
  contact_ = environment_.contact(pose_.position_m, velocity);
}

void ContactPlant::reset(const JointVector& q, const JointVector& qd) noexcept {
  plant_->reset(q, qd);
  evaluate_contact();
}

void ContactPlant::step(double dt_s, const JointVector& tau_nm) noexcept {
  const int steps = std::max(1, static_cast<int>(std::ceil(dt_s / max_step_s_ - 1e-9)));
  const double h = dt_s / steps;
  for (int s = 0; s < steps; ++s) {
    // j_ and contact_ hold the state at the start of this step (evaluated after the last one).
    tau_ = tau_nm;
    tau_.noalias() += j_.topRows<3>().transpose() * contact_.force_n;
    plant_->step(h, tau_);
    evaluate_contact();
  }
}

double ContactPlant::energy() noexcept { return plant_->energy() + environment_.stored_energy(pose_.position_m); }

}  // namespace motion::control
