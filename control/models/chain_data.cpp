#include "control/models/chain_data.hpp"

namespace motion::control {

ChainData::ChainData(const ChainModel& model) noexcept { (void)model; }

}  // namespace motion::control
