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
  for (const auto& b : s.buses) {
    const rt::BusDiagnostics& d = b.figures;
    if (!d.reported) continue;
    std::snprintf(buf, sizeof buf, "bus %-12s frames sent %llu, lost %llu (max %u in a row), bad %llu, WKC errors %llu\n",
                  b.name.c_str(), static_cast<unsigned long long>(d.frames_sent), static_cast<unsigned long long>(d.frames_lost),
                  d.max_lost_in_row, static_cast<unsigned long long>(d.bad_frames), static_cast<unsigned long long>(d.wkc_errors));
    out += buf;
    if (d.dc) {
      const rt::SignedHistogram& h = d.dc_phase_error;
      std::snprintf(buf, sizeof buf,
                    "bus %-12s DC phase error mean %+.0f ns, p1 %+lld ns, p99 %+lld ns, |p99| %lld ns, |max| %lld ns over %llu "
                    "cycles; lock restarts %llu\n",
                    b.name.c_str(), h.mean(), static_cast<long long>(h.percentile(0.01)), static_cast<long long>(h.percentile(0.99)),
                    static_cast<long long>(h.abs_percentile(0.99)), static_cast<long long>(h.max_abs()),
                    static_cast<unsigned long long>(h.count()), static_cast<unsigned long long>(d.dc_lock_restarts));
      out += buf;
    }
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
  j["buses"] = nlohmann::json::array();
  for (const auto& b : s.buses) j["buses"].push_back(bus_json(b));
  return j;
}

nlohmann::json bus_json(const BusSummary& b) {
  const rt::BusDiagnostics& d = b.figures;
  nlohmann::json j = {{"name", b.name}, {"backend", b.backend}, {"reported", d.reported}};
  if (!d.reported) return j;
  j["frames_sent"] = d.frames_sent;
  j["frames_received"] = d.frames_received;
  j["frames_lost"] = d.frames_lost;
  j["max_lost_in_row"] = d.max_lost_in_row;
  j["bad_frames"] = d.bad_frames;
  j["wkc_errors"] = d.wkc_errors;
  j["dc_lock_restarts"] = d.dc_lock_restarts;
  j["slaves"] = nlohmann::json::array();
  for (std::size_t i = 0; i < d.slave_count; ++i) j["slaves"].push_back({{"state", d.slave_state[i]}, {"code", d.slave_state_code[i]}});
  j["dc"] = d.dc;
  if (d.dc) {
    const rt::SignedHistogram& h = d.dc_phase_error;
    j["dc_rate_ppm"] = d.dc_rate_ppm;
    j["dc_phase_error_ns"] = {{"count", h.count()},         {"mean", h.mean()},
                              {"min", h.min()},             {"max", h.max()},
                              {"p01", h.percentile(0.01)},  {"p50", h.percentile(0.50)},
                              {"p99", h.percentile(0.99)},  {"abs_p99", h.abs_percentile(0.99)},
                              {"abs_max", h.max_abs()},     {"bin_ns", h.bin_ns()},
                              {"underflow", h.underflow()}, {"overflow", h.overflow()}};
  }
  return j;
}

}  // namespace motion::daemon
