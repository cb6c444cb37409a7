#pragma once

#include <optional>

#include "control/identification/base_parameters.hpp"
#include "control/identification/consistent_fit.hpp"
#include "control/identification/identification_samples.hpp"
#include "control/identification/least_squares_fit.hpp"

namespace motion::ident {

struct IdentifyOptions {
  JointTerms terms;  ///< stribeck = true asks for it; it is kept only on joints whose data excite it
  double stribeck_min_fraction = 0.05;  ///< of the samples below 2 vs for a joint's Stribeck term
  SampleOptions samples;
  FitOptions fit;
  ConsistentFitOptions consistent;
  BaseParameterOptions base;
};

/// Everything one identification found, for the model file and the reports.
struct Identification {
  ParameterLayout layout;
  BaseParameters base;
  SampleReport sample_report;
  IdentificationSamples samples;
  BaseEstimate estimate;             ///< weighted least squares, before consistency
  ConsistentParameters consistent;   ///< the physically consistent full π
  std::optional<control::ChainModel> model;  ///< the nominal kinematics with the identified π
  control::JointVector offset_nm;    ///< identified constant torques (not a part of any model file)
  double fit_seconds = 0.0;          ///< wall time from the recording to the model
};

/// From a recording to a model: samples (zero-phase filtered), base parameters of `nominal`'s
/// kinematics, weighted least squares, the consistent full parameters with `nominal` as the
/// prior for what the data cannot tell. Throws IdentificationError when the recording's joints
/// do not match `nominal`'s or when the data cannot identify the model.
Identification identify(const control::ChainModel& nominal, const Recording& recording, const IdentifyOptions& options);

/// Whether the samples dwell long enough at low speed on `joint` to identify a Stribeck term.
bool stribeck_excited(const IdentificationSamples& samples, Eigen::Index joint, double stribeck_velocity_rad_s,
                      double min_fraction);

}  // namespace motion::ident
