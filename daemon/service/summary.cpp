#include "daemon/service/summary.hpp"

#include <cstdio>

namespace motion::daemon {
namespace {

double us(rt::Nanos ns) { return static_cast<double>(ns) / 1000.0; }

}  // namespace

std::string format_summary(const RunSummary& s) {
  const auto& st = s.stats;
  char buf[512];
  std::string out;
  std::snprintf(buf, sizeof buf, "cycles %llu at %.0f Hz, overruns %llu (skipped %llu)\n",
                static_cast<unsigned long long>(st.cycles), 1e9 / static_cast<double>(s.period_ns),
                static_cast<unsigned long long>(st.overruns), static_cast<unsigned long long>(st.skipped_cycles));
  out += buf;
  std::snprintf(buf, sizeof buf, "wake latency  p50 %8.1f us  p99 %8.1f us  max %8.1f us\n", us(st.wake_p50),
                us(st.wake_p99), us(st.wake_max));
  out += buf;
  std::snprintf(buf, sizeof buf, "compute       p50 %8.1f us  p99 %8.1f us  max %8.1f us\n", us(st.compute_p50),
                us(st.compute_p99), us(st.compute_max));
  out += buf;
  std::snprintf(buf, sizeof buf, "phases p99    receive %.1f us  control %.1f us  transmit %.1f us\n",
                us(st.phase_p99[0]), us(st.phase_p99[1]), us(st.phase_p99[2]));
  out += buf;
  for (const auto& a : s.axes) {
    std::snprintf(buf, sizeof buf, "axis %-12s RMS tracking error %.3e rad (%.4f deg)\n", a.name.c_str(), a.rms_error_rad,
                  a.rms_error_rad * 57.29577951308232);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "max following error %.3e rad; faults %llu; dropped samples %llu, events %llu",
                s.max_following_error_rad, static_cast<unsigned long long>(s.faults),
                static_cast<unsigned long long>(s.samples_dropped), static_cast<unsigned long long>(s.events_dropped));
  out += buf;
  return out;
}

nlohmann::json summary_json(const RunSummary& s) {
  const auto& st = s.stats;
  nlohmann::json j;
  j["cycles"] = st.cycles;
  j["overruns"] = st.overruns;
  j["skipped_cycles"] = st.skipped_cycles;
  j["period_ns"] = s.period_ns;
  j["wake_latency_ns"] = {{"p50", st.wake_p50}, {"p99", st.wake_p99}, {"max", st.wake_max}};
  j["compute_ns"] = {{"p50", st.compute_p50}, {"p99", st.compute_p99}, {"max", st.compute_max}};
  j["phases_ns"] = {{"receive", {{"p99", st.phase_p99[0]}, {"max", st.phase_max[0]}}},
                    {"control", {{"p99", st.phase_p99[1]}, {"max", st.phase_max[1]}}},
                    {"transmit", {{"p99", st.phase_p99[2]}, {"max", st.phase_max[2]}}}};
  j["axes"] = nlohmann::json::array();
  for (const auto& a : s.axes) j["axes"].push_back({{"name", a.name}, {"group", a.group}, {"rms_error_rad", a.rms_error_rad}});
  j["max_following_error_rad"] = s.max_following_error_rad;
  j["faults"] = s.faults;
  j["dropped"] = {{"samples", s.samples_dropped}, {"events", s.events_dropped}};
  return j;
}

}  // namespace motion::daemon
