#pragma once

#include <kdl/chain.hpp>

#include "control/models/chain_model.hpp"

namespace motion::bench {

/// The same chain in KDL: per joint, a fixed segment for the joint origin, then a moving
/// segment whose tip frame is the link frame and whose inertia is the link's.
KDL::Chain to_kdl(const control::ChainModel& model);

}  // namespace motion::bench
