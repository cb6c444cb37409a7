#pragma once

#include <vector>

#include "config/loader.hpp"

namespace motion::daemon {

/// The loader's check of every `impedance` section (a group with law impedance, or one that
/// prepares it): the group's robot has task kinematics and a model; it states exactly the
/// robot's task axes (x, y, z for the delta-3, and rx, ry, rz for a chain); each axis passes
/// the law's discrete-time rule at rt.period_us (control::check_axis: ρ·T ≤ 0.1 with
/// ρ = max(√(K/M), B/M)), reported at that axis's stiffness or damping, whichever sets ρ; the
/// rest of the law's own validation (validate_impedance_config) at the key it names; and
/// `wrench: sensor` needs a force/torque sensor on the group's bus.
std::vector<config::Finding> check_impedance(const config::Config& config);

/// The loader's check of every bus `environment`: a simulated bus with a robot (the contact acts
/// on its tool point), planes that the contact model accepts, within its capacity, and a sensor
/// that its own constructor accepts at the bus period (a cut-off below Nyquist).
std::vector<config::Finding> check_environments(const config::Config& config);

}  // namespace motion::daemon
