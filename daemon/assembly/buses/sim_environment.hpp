#pragma once

#include "config/config.hpp"
#include "control/environment/environment.hpp"
#include "control/environment/force_torque_sensor.hpp"

namespace motion::daemon {

/// A simulated bus's surfaces from its `environment` section. Throws std::invalid_argument
/// from the planes' own checks (control/environment/contact_plane.hpp) or past their capacity.
control::Environment make_environment(const config::EnvironmentConfig& environment);

/// The simulated force/torque sensor's parameters from `environment.sensor` (checked by the
/// sensor when it is built, at the bus period).
control::ForceTorqueSensorParams force_sensor_params(const config::ForceSensorConfig& sensor);

}  // namespace motion::daemon
