#pragma once

#include <string>
#include <vector>

#include "control/identification/identify.hpp"
#include "control/identification/torque_validation.hpp"

namespace motion::ident_tool {

/// The base parameters, one row each: its leading parameter, the truth's value (if known), the
/// nominal model's, the weighted least-squares estimate with its standard deviation, and the
/// physically consistent model's.
std::string base_parameter_table(const ident::Identification& id, const control::ChainModel& nominal,
                                 const control::ChainModel* truth, const control::JointVector* true_offset_nm);

/// Per joint: Coulomb, viscous, offset and armature, true (if known), nominal, identified.
std::string joint_term_table(const ident::Identification& id, const control::ChainModel& nominal,
                             const control::ChainModel* truth, const control::JointVector* true_offset_nm);

/// Per joint, the rigid-body torque's RMS error on `samples` that the estimate's covariance
/// predicts (1σ), relative to the RMS of `rigid_nm` (rows × joints): √(mean_k y_kj C y_kjᵀ)
/// over the base regressor's rigid-body columns (not friction, not armature) with C their
/// covariance. What the torque noise alone leaves; an error well above it is a bias.
std::vector<double> predicted_rigid_error(const ident::Identification& id, const control::ChainModel& nominal,
                                          const ident::IdentificationSamples& samples, const Eigen::MatrixXd& rigid_nm);

/// Per joint: RMS of the measured torque, RMS of the prediction error, R².
std::string torque_fit_table(const std::vector<ident::JointFit>& fits, const control::ChainModel& model);

}  // namespace motion::ident_tool
