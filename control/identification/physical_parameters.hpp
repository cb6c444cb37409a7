#pragma once

#include <Eigen/Core>

#include "control/identification/parameter_layout.hpp"

namespace motion::ident {

/// π of a chain as its file gives it: each link's mass, m·c and inertia about the link origin,
/// each joint's friction (control/models/friction.hpp: fs = Fs − Fc where Fs > Fc), armature,
/// and the offsets `offset_nm` (zero if null). Terms the layout leaves out are skipped.
Eigen::VectorXd parameters_of(const control::ChainModel& model, const ParameterLayout& layout,
                              const control::JointVector* offset_nm = nullptr);

/// The chain `kinematics` (its joints, frames and limits) carrying the links, friction and
/// armature of π. Terms the layout lacks keep the values of `kinematics`. Throws
/// control::ModelError (naming the link) if π is not physically realisable: m ≤ 0 or an
/// inertia about the centre of mass that is not positive definite; friction is clamped at zero.
control::ChainModel model_with(const control::ChainModel& kinematics, const ParameterLayout& layout,
                               const Eigen::VectorXd& pi);

/// The offset of joint j in π (0 if the layout has none).
double offset_of(const ParameterLayout& layout, const Eigen::VectorXd& pi, Eigen::Index joint) noexcept;

}  // namespace motion::ident
