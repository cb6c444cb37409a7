#pragma once

#include <vector>

#include "control/environment/environment.hpp"
#include "control/kinematics/serial_kinematics.hpp"
#include "control/laws/cartesian_impedance.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/plants/contact_plant.hpp"

namespace motion::control::test {

/// Impedance parameters for the UR5 tests: translation M = 3 kg, K = 2000 N/m; rotation
/// M = 0.05 kg m², K = 50 N m/rad; B from the damping ratio ζ on every axis.
ImpedanceConfig ur5_impedance(double damping_ratio = 0.7, WrenchSource source = WrenchSource::kMeasured);

/// A table under the down pose's tool: a plane `gap_m` below the tool point, normal +z, with
/// Coulomb friction regularised at 5 cm/s. A sensed force is fed back through M_d⁻¹ like the
/// spring, so the friction's viscous slope μF_n/v_s must also stay within the sampled loop's
/// rule: 0.3·30 N/(0.05 m/s)/3 kg·1 ms = 0.06.
ContactPlaneParams table_below(const Vec3& tool_m, double gap_m, double stiffness_n_m = 2e4);

/// The UR5 under the impedance law in closed loop, one control period at a time: the plant is
/// ur5.urdf in a ContactPlant, the law has ur5.yaml (the same numbers: an exact model) and
/// reads the true state and the true contact wrench at the tool. `rotors` gives both the
/// reflected rotor inertia (with_rotors).
class ArmLoop {
 public:
  ArmLoop(const ImpedanceConfig& config, Eigen::Index task_dim, const std::vector<ContactPlaneParams>& planes,
          const JointVector& q0, const JointVector& qd0, bool rotors = false);

  /// One period: the law's torque from the current state, then the plant over the period.
  LawStatus cycle();

  CartesianImpedance& law() { return law_; }
  SerialKinematics& kinematics() { return law_kinematics_; }
  ChainDynamics& model() { return law_model_; }
  ContactPlant& plant() { return plant_; }
  TaskReference& reference() { return reference_; }
  const JointState& state() const { return state_; }
  const JointVector& torque() const { return tau_; }
  double period_s() const { return period_s_; }

 private:
  ChainDynamics law_model_;
  SerialKinematics law_kinematics_;
  CartesianImpedance law_;
  ContactPlant plant_;
  TaskReference reference_;
  JointState state_;
  JointVector tau_;
  TaskVector wrench_;
  double period_s_;
};

}  // namespace motion::control::test
