#pragma once

#include "control/models/chain_data.hpp"

namespace motion::control {

/// Composite-rigid-body algorithm: the joint-space inertia M(q) (full symmetric matrix,
/// armature on the diagonal). O(n²), link frames. RT-safe.
void crba(const ChainModel& model, ChainData& data, const JointVector& q, JointMatrix& m) noexcept;

}  // namespace motion::control
