#include "tests/netns/netns_master.hpp"

#include <unistd.h>

#include <cmath>
#include <thread>

#include "drivers/cia402/drive_state.hpp"
#include "rt/clock.hpp"
#include "rt/rt_setup.hpp"

namespace motion::netns {

void EventLog::post(rt::Severity s, rt::EventCode c, int axis, double value, double limit, const std::uint8_t*,
                    std::size_t) noexcept {
  const std::size_t n = n_.load(std::memory_order_relaxed);
  if (n == log_.size()) return;
  log_[n] = {cycle, s, c, axis, value, limit};
  n_.store(n + 1, std::memory_order_release);
}

const EventLog::Entry* EventLog::first(rt::EventCode c) const noexcept {
  for (std::size_t i = 0; i < size(); ++i) {
    if (log_[i].code == c) return &log_[i];
  }
  return nullptr;
}

std::string EventLog::describe() const {
  std::string s;
  for (std::size_t i = 0; i < size() && i < 10; ++i) {
    s += std::string(rt::event_name(log_[i].code)) + " axis " + std::to_string(log_[i].axis) + " cycle " +
         std::to_string(log_[i].cycle) + " value " + std::to_string(log_[i].value) + "; ";
  }
  return s;
}

std::string bin_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  std::string p(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  return p.substr(0, p.rfind('/'));
}

NetnsMaster::NetnsMaster(drivers::ethercat::EthercatBus& bus, rt::SteeredClock& clock)
    : bus_(bus), clock_(clock), records_(kMaxCycles) {}

bool NetnsMaster::run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes&) noexcept {
  using drivers::cia402::DriveState;
  const std::size_t k = n_;
  if (k >= stop_at_ || k >= kMaxCycles) return false;
  events.cycle = k;
  CycleRecord& r = records_[k];
  r.t_k = timing.t_k;
  r.t_k_mono = bus_.mono_of(timing.t_k);
  r.wake_late = timing.actual_wake - timing.planned_wake;
  const std::size_t before = events.size();
  r.status = bus_.receive(timing.t_k, image_, events);
  for (std::size_t i = before; i < events.size(); ++i) group_stop_ = group_stop_ || events.at(i).severity == rt::Severity::kFault;
  group_stop_ = group_stop_ || r.status == drivers::BusStatus::kFault;
  const auto goal = group_stop_ ? drivers::cia402::Goal::kQuickStop
                                : (enable && bus_.operational() ? drivers::cia402::Goal::kEnabled : drivers::cia402::Goal::kDisabled);
  bool all = image_.axis_count > 0;
  for (std::size_t i = 0; i < image_.axis_count; ++i) {
    all = all && drivers::cia402::decode_state(image_.feedback[i].statusword) == DriveState::kOperationEnabled;
  }
  if (all && enabled_at_ < 0 && !group_stop_) {
    enabled_at_ = static_cast<long>(k);
    t_enabled_ = timing.t_k;
    for (std::size_t i = 0; i < image_.axis_count; ++i) q0_[i] = image_.feedback[i].position_rad;
  }
  const double t = enabled_at_ >= 0 ? rt::to_seconds(timing.t_k - t_enabled_) : 0.0;
  for (std::size_t i = 0; i < image_.axis_count; ++i) {
    const drivers::AxisFeedback& fb = image_.feedback[i];
    drivers::AxisCommand& c = image_.command[i];
    const DriveState s = drivers::cia402::decode_state(fb.statusword);
    c.controlword = drivers::cia402::next_controlword(s, goal);
    c.mode = bus_.params().axes[i].mode;
    const double ref = enabled_at_ >= 0 ? q0_[i] + amplitude_rad * (1.0 - std::cos(2.0 * M_PI * frequency_hz * t)) : fb.position_rad;
    c.target_position_rad = s == DriveState::kOperationEnabled ? ref : fb.position_rad;
    r.sw[i] = fb.statusword;
    r.q[i] = fb.position_rad;
    r.ref[i] = ref;
  }
  r.fresh = image_.axis_count > 0 && image_.feedback[0].fresh;
  r.phase = bus_.phase();
  r.phase_error_ns = bus_.dc_lock().last_error_ns();
  r.frames_lost = bus_.diagnostics().frames_lost;
  bus_.transmit(timing.t_k, image_, events);
  ++n_;
  return true;
}

rt::StatsSummary NetnsMaster::run(std::uint64_t cycles) {
  stop_at_ = std::min<std::uint64_t>(n_ + cycles, kMaxCycles);
  rt::LoopConfig cfg;
  cfg.period_ns = bus_.params().period_ns;
  cfg.shift_ns = 0;
  cfg.overrun_limit = 0;
  rt::CycleLoop loop(clock_, cfg, *this);
  rt::RtSettings rs;
  rs.priority = 80;
  rt::prepare_process(rs);
  std::thread th([&loop, &rs] {
    rt::prepare_current_thread(rs);
    loop.run();
  });
  th.join();
  stats = loop.stats();
  return rt::summarize(stats);
}

}  // namespace motion::netns
