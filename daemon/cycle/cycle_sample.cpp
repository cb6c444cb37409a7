#include "daemon/cycle/cycle_sample.hpp"

namespace motion::daemon {

const char* group_state_name(GroupState state) noexcept {
  switch (state) {
    case GroupState::kDisabled: return "disabled";
    case GroupState::kEnabling: return "enabling";
    case GroupState::kEnabled: return "enabled";
    case GroupState::kStopping: return "stopping";
    case GroupState::kFault: return "fault";
    case GroupState::kShutdown: return "shutdown";
    case GroupState::kFinished: return "finished";
  }
  return "unknown";
}

}  // namespace motion::daemon
