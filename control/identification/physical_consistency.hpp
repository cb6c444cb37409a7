#pragma once

#include <Eigen/Core>

#include "control/identification/parameter_layout.hpp"

namespace motion::ident {

/// The pseudo-inertia of link i's ten parameters,
///   J = [ ½tr(I_O)·1 − I_O   h ]
///       [ hᵀ                 m ],
/// the second moment of the mass distribution ∫[r;1][r;1]ᵀ dm. J ≻ 0 exactly when m > 0 and the
/// inertia about the centre of mass is positive definite and satisfies the strict triangle
/// inequality (Wensing, Kim, Slotine 2017): the link can be made of matter.
Eigen::Matrix4d pseudo_inertia(const Eigen::VectorXd& pi, Eigen::Index link);

/// The ten parameters of a pseudo-inertia (its inverse map: I_O = tr(Σ)·1 − Σ).
Eigen::Matrix<double, kInertialPerLink, 1> link_parameters(const Eigen::Matrix4d& j);

/// True when every link's pseudo-inertia is positive definite (its smallest eigenvalue above
/// `margin` times its largest) and every Coulomb, viscous, Stribeck and armature term is ≥ 0.
bool physically_consistent(const ParameterLayout& layout, const Eigen::VectorXd& pi, double margin = 0.0);

}  // namespace motion::ident
