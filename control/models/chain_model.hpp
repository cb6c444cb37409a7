#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "control/models/friction.hpp"
#include "control/models/spatial.hpp"
#include "control/types.hpp"

namespace motion::control {

enum class JointType : std::uint8_t {
  kRevolute,   ///< rotation about the axis (rad)
  kPrismatic,  ///< translation along the axis (m)
};

/// Which coordinate axis a joint turns about (precomputed: the common case takes a shortcut).
enum class AxisKind : std::uint8_t { kX, kY, kZ, kGeneral };

/// Mass properties of one link, in the link's frame (the frame of the joint that moves it).
struct LinkInertia {
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();                  ///< centre of mass
  Mat3 inertia_kgm2 = Mat3::Zero();           ///< about the centre of mass, link axes
};

/// One joint and the link it moves, in URDF convention: the joint frame sits at `origin` in
/// the parent link's frame (xyz, then fixed-axis roll-pitch-yaw), and moves about/along `axis`
/// expressed in the joint frame. The child link's frame is the joint frame after the motion.
struct ChainJointSpec {
  std::string name;
  std::string link_name;
  JointType type = JointType::kRevolute;
  Vec3 origin_xyz_m = Vec3::Zero();
  Vec3 origin_rpy_rad = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  LinkInertia link;
  double armature_kgm2 = 0.0;   ///< reflected rotor inertia on the joint (adds to M's diagonal)
  double effort_limit = 0.0;    ///< N m or N; 0 = not given
  double velocity_limit = 0.0;  ///< rad/s or m/s; 0 = not given
  /// Position range (URDF <limit lower upper>); lower ≥ upper means not given (continuous).
  double position_lower = 0.0;
  double position_upper = 0.0;
  /// Joint friction (URDF <dynamics friction damping>: Coulomb and viscous). The chain's
  /// dynamics never apply it; plants and feedforward that model friction read it from here.
  FrictionParams friction;
};

/// A serial chain of rigid bodies on a fixed base: the constant part of the Model/Data split.
/// Built once (validated, derived quantities precomputed), then only read; every algorithm
/// takes it by const reference with a preallocated ChainData.
class ChainModel {
 public:
  /// Validates and builds. `source` names the file (or "code") for error messages.
  /// Throws ModelError naming source and element for: no joints, more than kMaxJoints,
  /// non-positive or non-finite mass, inertia not symmetric positive definite, zero axis.
  ChainModel(std::string name, const std::vector<ChainJointSpec>& joints, const Vec3& gravity_m_s2,
             const std::string& source = "code");

  Eigen::Index dof() const noexcept { return n_; }
  const std::string& name() const noexcept { return name_; }
  const Vec3& gravity() const noexcept { return gravity_; }
  const ChainJointSpec& spec(Eigen::Index i) const noexcept { return specs_[i]; }

  // Derived per-joint constants (RT-readable).
  JointType type(Eigen::Index i) const noexcept { return type_[i]; }
  const Mat3& origin_rotation(Eigen::Index i) const noexcept { return origin_r_[i]; }
  const Vec3& origin_translation(Eigen::Index i) const noexcept { return origin_p_[i]; }
  const Vec3& axis(Eigen::Index i) const noexcept { return axis_[i]; }  ///< unit length
  AxisKind axis_kind(Eigen::Index i) const noexcept { return axis_kind_[i]; }
  double mass(Eigen::Index i) const noexcept { return mass_[i]; }
  const Vec3& first_moment(Eigen::Index i) const noexcept { return h_[i]; }      ///< m c
  const Mat3& inertia_com(Eigen::Index i) const noexcept { return i_com_[i]; }
  const Mat3& inertia_origin(Eigen::Index i) const noexcept { return i_origin_[i]; }  ///< about link origin
  const Vec3& com(Eigen::Index i) const noexcept { return com_[i]; }
  double armature(Eigen::Index i) const noexcept { return armature_[i]; }

 private:
  std::string name_;
  Eigen::Index n_ = 0;
  Vec3 gravity_ = Vec3(0.0, 0.0, -9.81);
  std::array<ChainJointSpec, kMaxJoints> specs_{};
  std::array<JointType, kMaxJoints> type_{};
  std::array<Mat3, kMaxJoints> origin_r_{};
  std::array<Vec3, kMaxJoints> origin_p_{};
  std::array<Vec3, kMaxJoints> axis_{};
  std::array<AxisKind, kMaxJoints> axis_kind_{};
  std::array<double, kMaxJoints> mass_{};
  std::array<Vec3, kMaxJoints> h_{};
  std::array<Vec3, kMaxJoints> com_{};
  std::array<Mat3, kMaxJoints> i_com_{};
  std::array<Mat3, kMaxJoints> i_origin_{};
  std::array<double, kMaxJoints> armature_{};
};

/// Throws ModelError unless `inertia` is finite, symmetric and positive definite. `where`
/// prefixes the message (e.g. "ur5.urdf: link 'forearm'").
void validate_inertia(const LinkInertia& inertia, const std::string& where);

}  // namespace motion::control
