#include "control/models/two_link_arm.hpp"
#include "control/plants/rigid_plant.hpp"
#include "daemon/assembly/plant_factory.hpp"

namespace motion::daemon {
namespace {

/// A rigid plant together with the model it integrates (RigidPlant only borrows it).
class ModelPlant final : public control::Plant {
 public:
  ModelPlant(std::unique_ptr<control::DynamicsModel> model, const control::JointFriction& friction)
      : model_(std::move(model)), plant_(*model_, friction) {}
  Eigen::Index dof() const noexcept override { return plant_.dof(); }
  void reset(const control::JointVector& q, const control::JointVector& qd) noexcept override { plant_.reset(q, qd); }
  void step(double dt, const control::JointVector& tau) noexcept override { plant_.step(dt, tau); }
  const control::JointVector& position() const noexcept override { return plant_.position(); }
  const control::JointVector& velocity() const noexcept override { return plant_.velocity(); }
  double energy() noexcept override { return plant_.energy(); }

 private:
  std::unique_ptr<control::DynamicsModel> model_;
  control::RigidPlant plant_;
};

}  // namespace

std::unique_ptr<control::DynamicsModel> make_two_link_model() { return std::make_unique<control::TwoLinkArm>(); }

std::unique_ptr<control::Plant> make_rigid_2link_plant(const control::JointFriction& friction) {
  return std::make_unique<ModelPlant>(make_two_link_model(), friction);
}

}  // namespace motion::daemon
