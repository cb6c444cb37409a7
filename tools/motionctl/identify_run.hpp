#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "dds/motion_client.hpp"

namespace motion::motionctl {

struct IdentifyRequest {
  std::string group;  ///< empty: the group motiond serves
  double duration_s = 0.0;
  std::string out;    ///< absolute: motiond writes it, from its own working directory
};

/// The outcome of a run as `--json` prints it.
nlohmann::json identification_json(const dds::IdentificationStatus& status, const std::vector<std::string>& axes);

/// `motionctl identify`: sends the command, then follows the run in motiond/stats, showing its
/// phase on stderr (designing, exciting n %, fitting, done or failed with the reason) until it
/// ends. Returns the exit status: 0 done, 1 refused or failed, 2 motiond gone silent.
int run_identify(dds::MotionClient& client, const IdentifyRequest& request, bool json, double timeout_s);

}  // namespace motion::motionctl
