#include "tools/motionctl/identify_run.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

namespace motion::motionctl {

namespace {

constexpr int kExitRejected = 1;
constexpr int kExitNoDaemon = 2;

/// One line of progress: the phase, and the share of the excitation recorded while it plays.
std::string progress_text(const dds::IdentificationStatus& s) {
  std::string text = std::string("identify: ") + dds::identification_phase_name(s.phase);
  if (s.phase == dds::IdentificationPhase::kExciting) text += " " + std::to_string(static_cast<int>(std::floor(100.0 * s.progress))) + " %";
  return text;
}

}  // namespace

nlohmann::json identification_json(const dds::IdentificationStatus& s, const std::vector<std::string>& axes) {
  nlohmann::json r2 = nlohmann::json::object();
  for (std::size_t i = 0; i < s.r_squared.size(); ++i) r2[i < axes.size() ? axes[i] : std::to_string(i)] = s.r_squared[i];
  return {{"request_id", s.request_id},
          {"outcome", dds::identification_phase_name(s.phase)},
          {"path", s.path},
          {"message", s.message},
          {"condition_number", s.condition_number},
          {"r_squared", r2}};
}

int run_identify(dds::MotionClient& client, const IdentifyRequest& request, bool json, double timeout_s) {
  dds::CommandRequest r;
  r.kind = static_cast<std::uint8_t>(dds::CommandKind::kIdentify);
  r.group = request.group;
  r.duration_s = request.duration_s;
  r.path = request.out;  // as given: motiond refuses a relative one (its working directory is not ours)
  const auto reply = client.send(r, rt::from_seconds(timeout_s));
  if (!reply) {
    std::cerr << "motionctl: no reply from motiond within " << timeout_s << " s\n";
    return kExitNoDaemon;
  }
  if (!reply->accepted) {
    if (json) {
      std::cout << nlohmann::json{{"accepted", false}, {"reason", dds::reject_reason_name(reply->reason)}, {"message", reply->message}}.dump()
                << "\n";
    }
    std::cerr << "motionctl: rejected (" << dds::reject_reason_name(reply->reason) << "): " << reply->message << "\n";
    return kExitRejected;
  }
  // The run reports in motiond/stats, at once on every phase change and once a second besides:
  // motiond gone silent for the timeout means it is gone.
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::string shown;
  rt::Nanos last_stamp = 0;
  auto last_news = std::chrono::steady_clock::now();
  for (;;) {
    const auto stats = client.latest_stats();
    if (stats && stats->stamp != last_stamp) {
      last_stamp = stats->stamp;
      last_news = std::chrono::steady_clock::now();
      const dds::IdentificationStatus& s = stats->identification;
      if (s.request_id == reply->request_id) {
        const std::string text = progress_text(s);
        if (text != shown) {
          std::fprintf(stderr, "%s%s%s", tty ? "\r" : "", text.c_str(), tty ? "        " : "\n");
          shown = text;
        }
        if (s.finished()) {
          if (tty) std::fprintf(stderr, "\n");
          if (json) std::cout << identification_json(s, stats->axis_names).dump() << "\n";
          if (s.phase == dds::IdentificationPhase::kFailed) {
            std::cerr << "motionctl: identification failed: " << s.message << "\n";
            return kExitRejected;
          }
          if (!json) {
            std::printf("%s\nregressor condition number %.4g; R^2 per joint:", s.message.c_str(), s.condition_number);
            for (std::size_t i = 0; i < s.r_squared.size(); ++i) {
              std::printf(" %s %.6f", i < stats->axis_names.size() ? stats->axis_names[i].c_str() : "?", s.r_squared[i]);
            }
            std::printf("\n");
          }
          return 0;
        }
      }
    }
    if (std::chrono::steady_clock::now() - last_news > std::chrono::duration<double>(std::max(timeout_s, 5.0))) {
      std::cerr << "\nmotionctl: motiond published nothing for " << std::max(timeout_s, 5.0) << " s during the identification\n";
      return kExitNoDaemon;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace motion::motionctl
