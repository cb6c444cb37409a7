#pragma once

#include <functional>
#include <memory>
#include <string>

#include "config/config.hpp"
#include "daemon/cycle/group_command.hpp"
#include "daemon/service/identification_run.hpp"

namespace motion::daemon {

/// The group's identification run, from the config: its model as a serial chain (the group's
/// `model:`, else its bus's robot), the axes' limits for the excitation, the cycle period.
/// Null when the group's model cannot be identified, and `why_not` then says why (refused to the
/// client as it stands). Set-up only.
std::unique_ptr<IdentificationRun> make_identification(const config::Config& config, const config::GroupConfig& group,
                                                       std::function<bool(const GroupCommand&)> send, std::string& why_not);

/// Why motiond cannot write `path` (absolute): its directory missing or not writable by motiond,
/// or the file there not writable; empty when it can.
std::string output_path_refusal(const std::string& path);

}  // namespace motion::daemon
