#include "impedance_harness.hpp"

#include <cmath>
#include <memory>

#include "control/plants/chain_plant.hpp"
#include "ur5_fixture.hpp"

namespace motion::control::test {

ImpedanceConfig ur5_impedance(double zeta, WrenchSource source) {
  ImpedanceConfig c;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double m = i < 3 ? 3.0 : 0.05;
    const double k = i < 3 ? 2000.0 : 50.0;
    c.axis[i] = {m, 2.0 * zeta * std::sqrt(k * m), k};
  }
  c.period_s = 1e-3;
  c.wrench_source = source;
  c.torque_limit_nm.resize(6);
  c.torque_limit_nm << 150.0, 150.0, 150.0, 28.0, 28.0, 28.0;
  return c;
}

ContactPlaneParams table_below(const Vec3& tool_m, double gap_m, double stiffness_n_m) {
  ContactPlaneParams p;
  p.point_m = tool_m - Vec3(0.0, 0.0, gap_m);
  p.normal = Vec3::UnitZ();
  p.stiffness_n_m = stiffness_n_m;
  p.damping_n_s_m = 50.0;
  p.friction_coefficient = 0.3;
  p.friction_velocity_m_s = 0.05;
  return p;
}

namespace {

Environment environment_of(const std::vector<ContactPlaneParams>& planes) {
  Environment e;
  for (const ContactPlaneParams& p : planes) e.add(p);
  return e;
}

ChainModel arm(ChainModel model, bool rotors) { return rotors ? with_rotors(model) : model; }

}  // namespace

ArmLoop::ArmLoop(const ImpedanceConfig& config, Eigen::Index task_dim, const std::vector<ContactPlaneParams>& planes,
                 const JointVector& q0, const JointVector& qd0, bool rotors)
    : law_model_(arm(ur5_yaml(), rotors)),
      law_kinematics_(ur5_yaml(), ur5_kinematics_config(task_dim)),
      law_(law_kinematics_, law_model_, config),
      plant_(std::make_unique<ChainPlant>(arm(ur5_urdf(), rotors), JointFriction{}),
             std::make_unique<SerialKinematics>(ur5_urdf(), ur5_kinematics_config(6)), environment_of(planes)),
      period_s_(config.period_s) {
  plant_.reset(q0, qd0);
  state_.position = q0;
  state_.velocity = qd0;
  law_.reset(state_);
  // Hold where the tool is.
  reference_.resize(task_dim);
  TaskPose pose;
  law_kinematics_.forward(q0, pose);
  reference_.pose = pose;
  tau_.setZero(6);
  wrench_.setZero(task_dim);
}

LawStatus ArmLoop::cycle() {
  state_.position = plant_.position();
  state_.velocity = plant_.velocity();
  wrench_.setZero();
  wrench_.head<3>() = plant_.contact().force_n;  // a point contact: no torque about the tool point
  const LawStatus status = law_.update(reference_, wrench_, state_, period_s_, tau_);
  plant_.step(period_s_, tau_);
  return status;
}

}  // namespace motion::control::test
