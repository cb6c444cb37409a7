#pragma once

#include <vector>

#include <Eigen/Core>

#include "control/identification/identification_samples.hpp"
#include "control/models/chain_model.hpp"

namespace motion::ident {

struct JointFit {
  double rms_error_nm = 0.0;     ///< √mean((τ_measured − τ_predicted)²)
  double rms_measured_nm = 0.0;  ///< √mean(τ_measured²)
  double r_squared = 0.0;        ///< 1 − SS_res / SS_tot (SS_tot about the measured mean)
};

/// Per joint: how well `predicted` explains `measured` (rows × joints, same shape).
std::vector<JointFit> compare_torques(const Eigen::MatrixXd& measured, const Eigen::MatrixXd& predicted);

/// What a model predicts at the samples' states: its inverse dynamics (RNEA, armature included)
/// plus each joint's friction (spec().friction) and `offset_nm` (zero if null).
Eigen::MatrixXd predicted_torque(const control::ChainModel& model, const IdentificationSamples& samples,
                                 const control::JointVector* offset_nm = nullptr);

/// Only the rigid-body part, RNEA without friction (to compare models, not data).
Eigen::MatrixXd rigid_body_torque(const control::ChainModel& model, const IdentificationSamples& samples);

}  // namespace motion::ident
