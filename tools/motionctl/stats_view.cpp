#include "tools/motionctl/stats_view.hpp"

#include <cstdio>

#include "drivers/ethercat/al_state.hpp"

namespace motion::motionctl {
namespace {

using nlohmann::json;

double us(rt::Nanos ns) { return static_cast<double>(ns) / 1e3; }

json histogram_json(const dds::HistogramSummary& h) {
  return {{"count", h.count}, {"min_ns", h.min}, {"max_ns", h.max}, {"mean_ns", h.mean}, {"p50_ns", h.p50}, {"p99_ns", h.p99}};
}

bool is_ethercat(const dds::BusDiagnosticsSample& b) { return b.backend == "ethercat"; }

json slave_json(const dds::BusDiagnosticsSample& b, std::size_t i) {
  const std::uint16_t st = b.slave_state[i];
  const std::uint16_t code = i < b.slave_state_code.size() ? b.slave_state_code[i] : 0;
  json j{{"position", i}, {"state", st}, {"code", code}};
  if (is_ethercat(b)) {
    namespace ecat = drivers::ethercat;
    j["al_state"] = ecat::al_state_name(ecat::al_state_of(st));
    j["error"] = (st & ecat::kAlErrorFlag) != 0;
    j["code_text"] = ecat::al_status_code_text(code);
  }
  return j;
}

}  // namespace

json bus_json(const dds::BusDiagnosticsSample& b) {
  json j{{"name", b.name}, {"backend", b.backend}, {"reported", b.reported}};
  if (!b.reported) return j;
  j["frames_sent"] = b.frames_sent;
  j["frames_received"] = b.frames_received;
  j["frames_lost"] = b.frames_lost;
  j["max_lost_in_row"] = b.max_lost_in_row;
  j["bad_frames"] = b.bad_frames;
  j["wkc_errors"] = b.wkc_errors;
  j["dc_lock_restarts"] = b.dc_lock_restarts;
  j["slaves"] = json::array();
  for (std::size_t i = 0; i < b.slave_state.size(); ++i) j["slaves"].push_back(slave_json(b, i));
  j["dc"] = b.dc;
  if (b.dc) {
    const dds::SignedHistogramSummary& h = b.dc_phase_error;
    j["dc_rate_ppm"] = b.dc_rate_ppm;
    j["dc_last_ns"] = b.dc_last_ns;
    j["dc_phase_error_ns"] = {{"count", h.count}, {"mean", h.mean},       {"min", h.min},         {"max", h.max},
                              {"p01", h.p01},     {"p50", h.p50},         {"p99", h.p99},         {"abs_p99", h.abs_p99},
                              {"abs_max", h.abs_max}, {"bin_ns", h.bin_ns}, {"underflow", h.underflow},
                              {"overflow", h.overflow}, {"first_bin", h.first_bin}, {"counts", h.counts}};
  }
  return j;
}

json stats_json(const dds::StatsSample& s) {
  json j{{"stamp_ns", s.stamp},
         {"period_ns", s.period},
         {"cycles", s.cycles},
         {"overruns", s.overruns},
         {"max_consecutive_overruns", s.max_consecutive_overruns},
         {"skipped_cycles", s.skipped_cycles},
         {"wake_latency", histogram_json(s.wake_latency)},
         {"compute", histogram_json(s.compute)},
         {"state_queue_drops", s.queue_drops.state},
         {"event_queue_drops", s.queue_drops.event},
         {"command_queue_drops", s.queue_drops.command},
         {"state_write_drops", s.state_write_drops},
         {"event_write_drops", s.event_write_drops},
         {"commands_received", s.commands_received},
         {"commands_rejected", s.commands_rejected},
         {"commands_lost", s.commands_lost},
         {"law", s.law},
         {"group_state", dds::group_state_name(s.group_state)},
         {"version", s.version},
         {"dds_version", s.dds_version},
         {"config_hash", s.config_hash}};
  j["buses"] = json::array();
  for (const auto& b : s.buses) j["buses"].push_back(bus_json(b));
  return j;
}

void print_bus_lines(const dds::StatsSample& s) {
  for (const auto& b : s.buses) {
    if (!b.reported) continue;
    std::printf("bus %-10s %-8s frames sent %llu  lost %llu (max %u in a row)  bad %llu  WKC errors %llu", b.name.c_str(),
                b.backend.c_str(), static_cast<unsigned long long>(b.frames_sent), static_cast<unsigned long long>(b.frames_lost),
                b.max_lost_in_row, static_cast<unsigned long long>(b.bad_frames), static_cast<unsigned long long>(b.wkc_errors));
    if (b.dc) {
      const dds::SignedHistogramSummary& h = b.dc_phase_error;
      std::printf("\n    DC phase error  mean %+.2f us  p01 %+.1f us  p99 %+.1f us  |p99| %.1f us  |max| %.1f us  (%llu samples)"
                  "  rate %+.2f ppm  lock restarts %llu",
                  h.mean / 1e3, us(h.p01), us(h.p99), us(h.abs_p99), us(h.abs_max), static_cast<unsigned long long>(h.count),
                  b.dc_rate_ppm, static_cast<unsigned long long>(b.dc_lock_restarts));
    }
    for (std::size_t i = 0; i < b.slave_state.size(); ++i) {
      const json sl = slave_json(b, i);
      if (sl.contains("al_state")) {
        std::printf("\n    slave %zu  %s%s  AL status code 0x%04x (%s)", i, sl["al_state"].get<std::string>().c_str(),
                    sl["error"].get<bool>() ? " +error" : "", sl["code"].get<unsigned>(), sl["code_text"].get<std::string>().c_str());
      } else {
        std::printf("\n    slave %zu  state 0x%04x code 0x%04x", i, sl["state"].get<unsigned>(), sl["code"].get<unsigned>());
      }
    }
    std::printf("\n");
  }
}

void print_stats(const dds::StatsSample& s) {
  std::printf("cycles %llu at %.0f Hz   overruns %llu (max %llu in a row, %llu periods skipped)   group %s   law %s\n",
              static_cast<unsigned long long>(s.cycles), s.period > 0 ? 1e9 / static_cast<double>(s.period) : 0.0,
              static_cast<unsigned long long>(s.overruns), static_cast<unsigned long long>(s.max_consecutive_overruns),
              static_cast<unsigned long long>(s.skipped_cycles), dds::group_state_name(s.group_state), s.law.c_str());
  std::printf("wake latency  p50 %8.1f us  p99 %8.1f us  max %8.1f us\n", us(s.wake_latency.p50), us(s.wake_latency.p99),
              us(s.wake_latency.max));
  std::printf("compute       p50 %8.1f us  p99 %8.1f us  max %8.1f us\n", us(s.compute.p50), us(s.compute.p99), us(s.compute.max));
  std::printf("drops         state %llu  events %llu  commands %llu  writes %llu/%llu   commands %llu received, %llu rejected, %llu lost\n",
              static_cast<unsigned long long>(s.queue_drops.state), static_cast<unsigned long long>(s.queue_drops.event),
              static_cast<unsigned long long>(s.queue_drops.command), static_cast<unsigned long long>(s.state_write_drops),
              static_cast<unsigned long long>(s.event_write_drops), static_cast<unsigned long long>(s.commands_received),
              static_cast<unsigned long long>(s.commands_rejected), static_cast<unsigned long long>(s.commands_lost));
  print_bus_lines(s);
}

}  // namespace motion::motionctl
