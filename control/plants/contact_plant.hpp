#pragma once

#include <memory>

#include "control/environment/environment.hpp"
#include "control/kinematics/kinematics.hpp"
#include "control/plants/plant.hpp"

namespace motion::control {

/// A plant whose tool touches an Environment: a decorator around any plant with kinematics of
/// its tool (the truth's, not a controller's). The contact force F on the tool point enters the
/// joints as τ_contact = J_vᵀ F (J_v the linear rows of the tool Jacobian), on top of the drive
/// torques. The force is evaluated at the start of every internal step and held over it, so the
/// step is cut to at most `max_step_s`: a stiff surface needs short steps
/// (√(k/m)·h ≪ 1). After each step the contact is evaluated again at the new state, so contact()
/// describes the state the encoders see. Allocation-free and RT-safe after construction.
class ContactPlant final : public Plant {
 public:
  /// Takes the plant and the tool kinematics; throws std::invalid_argument when either is
  /// missing, their joint counts differ, or max_step_s ≤ 0.
  ContactPlant(std::unique_ptr<Plant> plant, std::unique_ptr<Kinematics> tool, Environment environment,
               double max_step_s = 1e-4);

  Eigen::Index dof() const noexcept override { return plant_->dof(); }
  void reset(const JointVector& q, const JointVector& qd) noexcept override;
  void step(double dt_s, const JointVector& tau_nm) noexcept override;
  const JointVector& position() const noexcept override { return plant_->position(); }
  const JointVector& velocity() const noexcept override { return plant_->velocity(); }
  /// The plant's energy plus the elastic energy in the surfaces' springs.
  double energy() noexcept override;

  /// Contact at the current state: force on the tool point (base frame) and penetration.
  const EnvironmentContact& contact() const noexcept { return contact_; }
  /// The tool's pose at the current state.
  const TaskPose& tool_pose() const noexcept { return pose_; }
  const Environment& environment() const noexcept { return environment_; }
  const Plant& inner() const noexcept { return *plant_; }

 private:
  void evaluate_contact() noexcept;

  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Kinematics> tool_;
  Environment environment_;
  double max_step_s_;
  EnvironmentContact contact_;
  TaskPose pose_;
  TaskJacobian j_;
  JointVector tau_;
};

}  // namespace motion::control
