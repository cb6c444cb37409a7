#pragma once

#include <Eigen/Geometry>

#include "control/compliant/compliant_mount.hpp"
#include "control/environment/contact_plane.hpp"
#include "control/models/chain_data.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/friction.hpp"
#include "control/plants/plant.hpp"

namespace motion::control {

/// A rigid serial chain with a compliant sensor at its flange carrying a tool, optionally
/// touching a contact plane at the tool centre point: one state (q, q̇, and the tool as a free
/// rigid body) integrated by RK4 with the joint torques held over a step. The mount's frame
/// (its compliance centre O and its axes) is fixed in the last link at `mount_in_last_link`;
/// its pose and twist come from the chain's forward kinematics, so the mount's springs act in
/// the rotating flange frame, and its wrench on the flange enters the chain as Jᵀ (F; τ_O)
/// (J the geometric Jacobian of O) within every RK4 stage. Joint friction as ChainPlant has
/// it. Allocation-free and RT-safe after construction.
class CompliantChainPlant final : public Plant {
 public:
  /// `contact` may be null (free space) and must outlive the plant. Throws
  /// std::invalid_argument for invalid mount parameters or a non-finite mount frame.
  CompliantChainPlant(const ChainModel& model, const JointFriction& friction, const CompliantMountParams& mount,
                      const Eigen::Isometry3d& mount_in_last_link, const ContactPlane* contact = nullptr);

  Eigen::Index dof() const noexcept override { return dyn_.dof(); }
  /// Joints at q with velocity qd; the tool hangs in its static equilibrium under the flange at
  /// q, moving with the flange.
  void reset(const JointVector& q, const JointVector& qd) noexcept override;
  /// Joints at q with velocity qd and the tool in the state given.
  void reset(const JointVector& q, const JointVector& qd, const ToolState& tool) noexcept;
  /// Joint torques `tau_nm` held for dt_s.
  void step(double dt_s, const JointVector& tau_nm) noexcept override;
  const JointVector& position() const noexcept override { return q_; }
  const JointVector& velocity() const noexcept override { return qd_; }
  /// The chain's kinetic and potential energy, the tool's, and the mount's springs (J); the
  /// contact's spring is not counted.
  double energy() noexcept override;

  const CompliantMount& mount() const noexcept { return mount_; }
  const ChainModel& model() const noexcept { return dyn_.model(); }
  const ToolState& tool() const noexcept { return tool_; }
  Vec3 gravity() const noexcept { return dyn_.model().gravity(); }
  /// The mount frame's pose and twist at the current state (base frame).
  FlangeMotion flange() noexcept;
  /// The contact at the current state (zero force in free space).
  ContactForce contact() const noexcept;
  /// The virtual TCP: the flange's pose carried through the undeflected tool (base frame).
  Vec3 virtual_tcp() noexcept;
  /// The TCP's displacement from the virtual TCP (distance convention) and the tool's rotation
  /// vector relative to the flange, both in the flange's (the sensor's) axes.
  Vec6 sensor_displacement() noexcept;
  /// The joint torques that hold the current state at rest: the chain's gravity torque minus
  /// Jᵀ of the mount's wrench on the flange. RT-safe.
  JointVector holding_torque() noexcept;

 private:
  struct State {
    JointVector q, qd;
    ToolState tool;
  };
  struct Rate {
    JointVector qd, qdd;
    ToolRate tool;
  };
  /// Flange motion and the Jacobian of O at (q, q̇) into j_.
  FlangeMotion flange_at(const JointVector& q, const JointVector& qd) noexcept;
  void rate(const State& s, const JointVector& tau, Rate& r) noexcept;
  static void advance(const State& s, const Rate& r, double h, State& out) noexcept;

  ChainDynamics dyn_;
  ChainData kin_;
  JointFriction friction_;
  CompliantMount mount_;
  Eigen::Isometry3d mount_frame_;
  const ContactPlane* contact_;
  JointVector q_, qd_, fric_, net_;
  ToolState tool_;
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints> j_;
  State stage_;
  Rate k1_, k2_, k3_, k4_, sum_;
};

}  // namespace motion::control
