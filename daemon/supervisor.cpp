#include "daemon/supervisor.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "rt/clock.hpp"

namespace motion::daemon {

std::string Naming::describe(const rt::Event& e) const {
  const auto pick = [](const std::vector<std::string>& names, std::size_t i) {
    return i < names.size() ? names[i] : std::to_string(i);
  };
  std::string out;
  const std::vector<std::string>* axes = nullptr;
  switch (e.source) {
    case rt::EventSource::kLoop: return "loop";
    case rt::EventSource::kBus:
      out = "bus " + pick(buses, e.source_index);
      if (e.source_index < bus_axes.size()) axes = &bus_axes[e.source_index];
      break;
    case rt::EventSource::kGroup:
      out = "group " + pick(groups, e.source_index);
      if (e.source_index < group_axes.size()) axes = &group_axes[e.source_index];
      break;
  }
  if (e.axis >= 0) out += " axis " + (axes ? pick(*axes, static_cast<std::size_t>(e.axis)) : std::to_string(e.axis));
  return out;
}

Supervisor::Supervisor(rt::CycleLoop& loop, MotionCycle& cycle, Naming naming, double status_interval_s)
    : loop_(loop),
      cycle_(cycle),
      naming_(std::move(naming)),
      status_interval_ns_(rt::from_seconds(status_interval_s)),
      latest_(cycle.group_count()) {
  next_status_ = rt::monotonic_now() + status_interval_ns_;
}

void Supervisor::log_event(const rt::Event& e, const std::string& note) const {
  const char* name = rt::event_name(e.code);
  if (e.code == rt::EventCode::kStateChange) {
    spdlog::info("[cycle {}] {} state {} -> {}", e.cycle, naming_.describe(e), group_state_name(static_cast<GroupState>(std::lround(e.limit))),
                 group_state_name(static_cast<GroupState>(std::lround(e.value))));
    return;
  }
  std::string raw;
  for (std::size_t i = 0; i < e.raw_len; ++i) raw += fmt::format("{:02X}", e.raw[i]);
  const auto level = e.severity == rt::Severity::kFault     ? spdlog::level::err
                     : e.severity == rt::Severity::kWarning ? spdlog::level::warn
                                                            : spdlog::level::info;
  spdlog::log(level, "[cycle {}] #{} {} {}: {} value {:.6g} limit {:.6g}{}{}{}{}", e.cycle, e.sequence,
              rt::severity_name(e.severity), name, naming_.describe(e), e.value, e.limit, raw.empty() ? "" : " raw ",
              raw, note.empty() ? "" : " ", note);
}

void Supervisor::log_overruns() {
  if (!overruns_.empty()) spdlog::warn("{}", overruns_.take_line());
}

void Supervisor::log_status() {
  log_overruns();
  const char* state = latest_.empty() ? "none" : group_state_name(latest_.front().state);
  spdlog::info("cycles {} | wake p99 {:.1f} us max {:.1f} us | compute p99 {:.1f} us | overruns {} | state {} | "
               "max following error {:.2e} rad",
               stats_.cycles, static_cast<double>(stats_.wake_p99) / 1e3, static_cast<double>(stats_.wake_max) / 1e3,
               static_cast<double>(stats_.compute_p99) / 1e3, stats_.overruns, state, max_error_since_status_);
  max_error_since_status_ = 0.0;
}

void Supervisor::set_status_interval(double seconds) {
  status_interval_ns_ = rt::from_seconds(seconds);
  next_status_ = rt::monotonic_now() + status_interval_ns_;
}

void Supervisor::poll() {
  rt::Event e;
  while (cycle_.events().pop(e)) {
    std::string note;
    if (e.severity == rt::Severity::kFault) {
      ++faults_;
      if (on_fault) note = on_fault(e);
    }
    if (e.code == rt::EventCode::kOverrun) overruns_.add(e);
    else log_event(e, note);
    if (on_event) on_event(e);
  }
  CycleSample s;
  while (cycle_.samples().try_pop(s)) {
    ++samples_;
    for (std::size_t i = 0; i < s.axis_count; ++i) {
      max_error_since_status_ = std::max(max_error_since_status_, std::abs(s.following_error_rad[i]));
    }
    if (s.group < latest_.size()) latest_[s.group] = s;
    if (on_sample) on_sample(s);
  }
  loop_.read_summary(stats_);
  const rt::Nanos now = rt::monotonic_now();
  if (status_interval_ns_ > 0 && now >= next_status_) {
    next_status_ += status_interval_ns_;
    log_status();
  }
  if (status_interval_ns_ == 0 && now >= next_overrun_line_) {
    next_overrun_line_ = now + rt::kNanosPerSecond;
    log_overruns();
  }
  if (loop_.finished()) log_overruns();
}

}  // namespace motion::daemon
