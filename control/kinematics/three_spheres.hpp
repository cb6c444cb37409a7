#pragma once

#include "control/kinematics/kinematics.hpp"

namespace motion::control {

/// The point at distance r from each of three centres, on the side of their plane with the
/// smaller z (the "lower" solution of a delta's forward kinematics). With a = c1 − c0,
/// b = c2 − c0 and n = a × b, the solutions are o ± h n/|n|, o the circumcentre of the three
/// centres and h² = r² − |o − c0|².
///   kUnreachable: the circumradius exceeds r (the three spheres do not meet);
///   kSingular: the centres are (nearly) collinear, so the solution line is undefined.
/// `p` is written only on kOk. RT-safe.
KinematicsStatus intersect_three_spheres(const Vec3& c0, const Vec3& c1, const Vec3& c2, double r, Vec3& p) noexcept;

}  // namespace motion::control
