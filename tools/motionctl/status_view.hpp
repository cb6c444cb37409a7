#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "dds/telemetry_types.hpp"

namespace motion::motionctl {

/// The latest cycle of motiond/state as `motionctl status --json` prints it: the group's state,
/// every axis, the tool point and the impedance law's wrench and force targets (null where they
/// do not apply), and the loop's figures from motiond/stats when there are any.
nlohmann::json status_json(const dds::StateSample& s, const std::optional<dds::StatsSample>& stats);
/// The human form of status_json.
void print_status(const dds::StateSample& s, const std::optional<dds::StatsSample>& stats);

}  // namespace motion::motionctl
