#pragma once

#include "control/compliant/compliant_mount.hpp"
#include "control/environment/contact_plane.hpp"
#include "control/plants/gantry.hpp"
#include "control/plants/plant.hpp"

namespace motion::control {

/// A Cartesian gantry with a compliant sensor at its flange carrying a tool, optionally touching
/// a contact plane at the tool centre point: one state (axes, and the tool as a free rigid
/// body) integrated by RK4 with the motor forces held over a step, so the tool's reaction on the
/// z carriage and the contact's force on the tool act within the step. The flange's compliance
/// centre sits at the axis positions q (m). Allocation-free and RT-safe after construction.
class CompliantGantryPlant final : public Plant {
 public:
  /// `contact` may be null (free space) and must outlive the plant. Throws
  /// std::invalid_argument for invalid gantry or mount parameters.
  CompliantGantryPlant(const GantryParams& gantry, const CompliantMountParams& mount,
                       const ContactPlane* contact = nullptr);

  Eigen::Index dof() const noexcept override { return 3; }
  /// Axes at q with velocity qd; the tool hangs in its static equilibrium, moving with the flange.
  void reset(const JointVector& q, const JointVector& qd) noexcept override;
  /// Motor forces `force_n` (N) held for dt_s.
  void step(double dt_s, const JointVector& force_n) noexcept override;
  const JointVector& position() const noexcept override { return q_; }
  const JointVector& velocity() const noexcept override { return qd_; }
  /// Gantry and tool kinetic energy, spring energy, potential energy in gravity (J); the
  /// contact's spring is not counted.
  double energy() noexcept override;

  const CompliantMount& mount() const noexcept { return mount_; }
  const GantryParams& gantry() const noexcept { return gantry_; }
  const ToolState& tool() const noexcept { return tool_; }
  FlangeMotion flange() const noexcept;
  /// The contact at the current state (zero force in free space).
  ContactForce contact() const noexcept;
  /// The tool centre point's displacement from where an undeflected tool would hold it (the
  /// distance convention: tcp − virtual tcp; rotation vector of the tool relative to the
  /// flange), base axes.
  Vec6 displacement() const noexcept;
  /// The virtual TCP: the flange's pose carried through the undeflected tool (base frame).
  Vec3 virtual_tcp() const noexcept;
  Vec3 gravity() const noexcept { return Vec3(0.0, 0.0, -gantry_.gravity_m_s2); }

 private:
  struct State {
    Vec3 q, qd;
    ToolState tool;
  };
  struct Rate {
    Vec3 qd, qdd;
    ToolRate tool;
  };
  Rate rate(const State& s, const Vec3& force_n) const noexcept;
  static State advance(const State& s, const Rate& r, double h) noexcept;

  GantryParams gantry_;
  CompliantMount mount_;
  const ContactPlane* contact_;
  JointVector q_, qd_;
  ToolState tool_;
};

}  // namespace motion::control
