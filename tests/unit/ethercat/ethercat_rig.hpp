#pragma once

#include <array>
#include <memory>
#include <vector>

#include "drivers/ethercat/ethercat_bus.hpp"
#include "drivers/ethercat/memory_port.hpp"
#include "rt/clock.hpp"
#include "tools/motion-ecat-sim/segment.hpp"

namespace motion::drivers::ethercat::test {

/// Events a bus posts, kept with the cycle they came in. Preallocated: RT-safe recording.
class Events final : public EventSink {
 public:
  struct Entry {
    std::uint64_t cycle;
    rt::Severity severity;
    rt::EventCode code;
    int axis;
    double value, limit;
    std::array<std::uint8_t, 8> raw;
    std::size_t raw_len;
  };
  void post(rt::Severity s, rt::EventCode c, int axis, double value, double limit, const std::uint8_t* raw,
            std::size_t raw_len) noexcept override {
    if (n_ == log_.size()) return;
    Entry& e = log_[n_++];
    e = {cycle, s, c, axis, value, limit, {}, raw_len};
    for (std::size_t i = 0; i < raw_len && i < 8; ++i) e.raw[i] = raw[i];
  }
  const Entry* first(rt::EventCode c) const noexcept {
    for (std::size_t i = 0; i < n_; ++i) {
      if (log_[i].code == c) return &log_[i];
    }
    return nullptr;
  }
  std::size_t count(rt::EventCode c) const noexcept {
    std::size_t k = 0;
    for (std::size_t i = 0; i < n_; ++i) k += log_[i].code == c ? 1 : 0;
    return k;
  }
  std::size_t size() const noexcept { return n_; }
  std::uint64_t cycle = 0;

 private:
  std::array<Entry, 256> log_{};
  std::size_t n_ = 0;
};

/// A master and a simulated segment in one process on simulated time: frames go through the
/// segment the moment they are sent. The loop is run by hand, cycle by cycle.
struct Rig {
  explicit Rig(std::size_t slaves, OperatingMode mode = OperatingMode::kCyclicSyncPosition,
               const ecatsim::SegmentParams& seg_params = {}, rt::Nanos period = rt::kNanosPerMilli,
               bool steer = true)
      : clock(1'000 * rt::kNanosPerSecond), segment(with_slaves(seg_params, slaves), clock.now()), steer_(steer) {
    params.name = "ecat-test";
    params.period_ns = period;
    params.dc_static_frames = 500;
    params.dc_lock_cycles = 20;
    for (std::size_t i = 0; i < slaves; ++i) {
      EthercatAxisParams a;
      a.name = "axis" + std::to_string(i);
      a.position = static_cast<std::uint16_t>(i);
      a.vendor_id = 0x00000C0D;
      a.product_code = 0x00000402;
      a.mode = mode;
      params.axes.push_back(a);
    }
  }
  /// Builds the bus from `params` (tests may change them first).
  void make_bus() {
    auto p = std::make_unique<MemoryPort>(segment, clock, &clock);
    port = p.get();
    bus = std::make_unique<EthercatBus>(params, std::move(p), steer_ ? &time_base : nullptr, &clock);
  }
  static ecatsim::SegmentParams with_slaves(ecatsim::SegmentParams p, std::size_t n) {
    p.slaves = n;
    return p;
  }

  /// One cycle at t_k: sleep to t_k on the master time base, receive, command, transmit.
  void cycle(bool enable = true) {
    const rt::Nanos mono = time_base_or_identity_to_mono(t_k);
    if (mono > clock.now()) clock.advance(mono - clock.now());
    segment.tick(clock.now());
    events.cycle = k;
    status = bus->receive(t_k, image, events);
    for (std::size_t i = 0; i < image.axis_count; ++i) {
      AxisCommand& c = image.command[i];
      const cia402::DriveState s = cia402::decode_state(image.feedback[i].statusword);
      c.controlword = cia402::next_controlword(s, enable ? cia402::Goal::kEnabled : cia402::Goal::kDisabled);
      c.mode = params.axes[i].mode;
      if (s != cia402::DriveState::kOperationEnabled) c.target_position_rad = image.feedback[i].position_rad;
    }
    if (on_command) on_command(*this);
    bus->transmit(t_k, image, events);
    t_k += params.period_ns;
    ++k;
  }
  rt::Nanos time_base_or_identity_to_mono(rt::Nanos master) const { return bus->mono_of(master); }
  void start() {
    if (!bus) make_bus();
    bus->activate();
    const rt::Nanos now = steer_ ? time_base.to_master(clock.now()) : clock.now();
    t_k = (now / params.period_ns + 1) * params.period_ns;
  }
  /// Cycles until every slave is in OP (at most `limit`); returns the cycles it took, or −1.
  long run_to_op(long limit = 2000) {
    for (long n = 0; n < limit; ++n) {
      if (bus->operational()) return n;
      cycle();
    }
    return bus->operational() ? limit : -1;
  }

  rt::SimClock clock;
  rt::SteeredClock time_base;
  ecatsim::Segment segment;
  EthercatBusParams params;
  MemoryPort* port = nullptr;
  std::unique_ptr<EthercatBus> bus;
  ProcessImage image{};
  Events events;
  BusStatus status = BusStatus::kOk;
  rt::Nanos t_k = 0;
  std::uint64_t k = 0;
  void (*on_command)(Rig&) = nullptr;
  bool steer_;
};

}  // namespace motion::drivers::ethercat::test
