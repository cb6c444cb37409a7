// EthercatBus::receive() / transmit(): one frame per cycle, checked datagram by datagram.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "drivers/cia402/drive_state.hpp"
#include "drivers/cia402/operating_mode.hpp"
#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/coe.hpp"
#include "drivers/ethercat/ethercat_bus.hpp"
#include "drivers/ethercat/registers.hpp"
#include "rt/clock.hpp"

namespace motion::drivers::ethercat {
namespace {

constexpr std::size_t kMaxFramesPerReceive = 64;  // bounds the cycle's work on a flooded link
constexpr std::uint16_t kAlReadBytes = 6;         // AL status, reserved, AL status code

// What one slave adds to the LRW's working counter in each state: the mailbox-status byte and the
// inputs are read from PRE-OP on (+1); SM2 takes outputs only in OP (+2).
constexpr std::uint16_t image_wkc(AlState s) noexcept {
  switch (s) {
    case AlState::kPreOp:
    case AlState::kSafeOp: return wkc_read;
    case AlState::kOp: return wkc_read_write;
    default: return 0;
  }
}

}  // namespace

std::uint16_t EthercatBus::expected_image_wkc() const noexcept {
  std::uint16_t w = 0;
  for (std::size_t i = 0; i < axis_count_; ++i) w = static_cast<std::uint16_t>(w + image_wkc(al_state_of(diag_.al_status[i])));
  return w;
}

void EthercatBus::fail_startup(int axis, EventSink& events) noexcept {
  if (phase_ == StartupPhase::kFailed) return;
  phase_ = StartupPhase::kFailed;
  const std::size_t i = axis >= 0 ? static_cast<std::size_t>(axis) : 0;
  std::uint8_t raw[4];
  put_u16(raw, diag_.al_status[i]);
  put_u16(raw + 2, diag_.al_code[i]);
  events.post(rt::Severity::kFault, rt::EventCode::kSlaveStateChange, axis, static_cast<double>(diag_.al_status[i]),
              static_cast<double>(diag_.al_code[i]), raw, 4);
}

void EthercatBus::track_dc_lock() noexcept {
  if (phase_ != StartupPhase::kOperational) return;
  const bool inside = std::abs(lock_.last_error_ns()) < static_cast<double>(params_.dc_lock_threshold_ns);
  if (dc_locked_ && !inside) ++diag_.dc_lock_restarts;
  dc_locked_ = inside;
}

void EthercatBus::process_frame(const ParsedFrame& f, EventSink& events) noexcept {
  ++diag_.frames_returned;
  returned_ = true;
  bool wkc_ok = true, inputs_ok = false;
  const DatagramView* image = nullptr;
  // First the AL states of this frame: the LRW's expected working counter depends on them.
  for (std::size_t j = 0; j < sent_count_; ++j) {
    const Sent& s = sent_[j];
    const DatagramView& d = f.datagram[j];
    if (s.slot != Slot::kAlStatus) continue;
    if (d.wkc() != 1) {
      wkc_ok = false;  // the slave did not answer: gone from the segment, or its link broke
      diag_.al_status[s.axis] = 0;
      continue;
    }
    diag_.al_status[s.axis] = get_u16(d.data);
    diag_.al_code[s.axis] = get_u16(d.data + 4);
  }
  const auto n = static_cast<std::uint16_t>(axis_count_);
  for (std::size_t j = 0; j < sent_count_; ++j) {
    const Sent& s = sent_[j];
    const DatagramView& d = f.datagram[j];
    switch (s.slot) {
      case Slot::kDc: {
        // The reference clock reads (+1), every other slave writes (+1 each).
        if (d.wkc() != n) {
          wkc_ok = false;
          break;
        }
        const auto ref = static_cast<std::int64_t>(get_u64(d.data));
        const rt::Nanos now = mono_->now();
        lock_.update(ref, tx_master_, now, last_dc_mono_ != 0 ? tx_mono_ - last_dc_mono_ : 0, time_base_);
        last_dc_mono_ = tx_mono_;
        track_dc_lock();
        break;
      }
      case Slot::kImage: image = &d; break;
      case Slot::kAlStatus: break;
      case Slot::kSyncStop:
      case Slot::kSyncStart:
      case Slot::kSyncCycle:
      case Slot::kSyncActivate:
        if (d.wkc() != n) {
          fail_startup(-1, events);
        } else if (s.slot == Slot::kSyncActivate) {
          sync_confirmed_ = true;
        }
        break;
      case Slot::kAlControl:
        if (d.wkc() != n) fail_startup(-1, events);
        break;
      case Slot::kMailbox: {
        if (d.wkc() != 1) break;  // still empty, or read by someone else: asked again when full
        ++diag_.mailbox_reads;
        CoeEmergency e;
        if (decode_coe_emergency(d.data, d.length, e)) {
          ++diag_.emergencies;
          diag_.last_emergency_code = e.error_code;
          axes_[s.axis].in.error_code = e.error_code;
          events.post(e.error_code == 0 ? rt::Severity::kInfo : rt::Severity::kFault, rt::EventCode::kEmergency, s.axis,
                      static_cast<double>(e.error_code), 0.0, e.raw.data(), 8);
        }
        break;
      }
    }
  }
  if (image != nullptr) {
    const std::uint16_t expect = expected_image_wkc();
    if (image->wkc() != expect || expect == 0) {
      wkc_ok = image->wkc() == expect;  // nobody in a state that exchanges process data: not an error
      if (image->wkc() != expect) {
        ++diag_.wkc_errors_in_row;
        if (diag_.wkc_errors_in_row >= params_.wkc_error_limit && !diag_.wkc_fault) {
          diag_.wkc_fault = true;
          events.post(rt::Severity::kFault, rt::EventCode::kWorkingCounter, -1, static_cast<double>(image->wkc()),
                      static_cast<double>(expect));
        }
      }
    } else {
      // Inputs are valid from SAFE-OP on; the mailbox-status byte in any state.
      bool inputs_valid = true;
      for (std::size_t i = 0; i < axis_count_; ++i) {
        const AlState st = al_state_of(diag_.al_status[i]);
        inputs_valid = inputs_valid && (st == AlState::kSafeOp || st == AlState::kOp);
      }
      for (std::size_t i = 0; i < axis_count_; ++i) {
        Axis& a = axes_[i];
        a.mailbox_full = (image->data[a.status_offset] & kSmStatusMailboxFull) != 0;
        if (!inputs_valid) continue;
        const std::uint16_t err = a.in.error_code;
        a.tx.unpack(image->data + a.in_offset, a.in);
        if (!a.tx.contains(PdoField::kErrorCode)) a.in.error_code = err;
        a.has_data = true;
      }
      inputs_ok = inputs_valid;
    }
  } else {
    wkc_ok = false;
  }
  if (!wkc_ok) {
    ++diag_.wkc_errors;
  } else {
    diag_.wkc_errors_in_row = 0;
  }
  fresh_ = wkc_ok && inputs_ok;
}

void EthercatBus::advance_startup(rt::Nanos t_k, EventSink& events) noexcept {
  bool all = true, any_error = false;
  int bad = -1;
  const AlState want = phase_ == StartupPhase::kSafeOpRequested ? AlState::kSafeOp : AlState::kOp;
  for (std::size_t i = 0; i < axis_count_; ++i) {
    const std::uint16_t st = diag_.al_status[i];
    if ((st & kAlErrorFlag) != 0 && bad < 0) {
      any_error = true;
      bad = static_cast<int>(i);
    }
    all = all && al_state_of(st) == want && (st & kAlErrorFlag) == 0;
  }
  switch (phase_) {
    case StartupPhase::kSync0Requested:
      if (sync_confirmed_) {
        al_request_ = AlState::kSafeOp;
        al_request_pending_ = true;
        phase_ = StartupPhase::kSafeOpRequested;
        phase_deadline_ = cycle_ + static_cast<std::uint64_t>(params_.state_timeout_ns / params_.period_ns);
      }
      break;
    case StartupPhase::kSafeOpRequested:
    case StartupPhase::kOpRequested:
      if (any_error) {
        fail_startup(bad, events);
      } else if (all) {
        if (phase_ == StartupPhase::kSafeOpRequested) {
          phase_ = StartupPhase::kSafeOp;
          phase_deadline_ = cycle_ + static_cast<std::uint64_t>(params_.state_timeout_ns / params_.period_ns);
        } else {
          phase_ = StartupPhase::kOperational;
          diag_.op_cycle = cycle_;
          // The phase error is counted from OP on: what the lock holds in operation, not its
          // pull-in during start-up.
          lock_.reset_statistics();
          dc_locked_ = true;
        }
      } else if (cycle_ > phase_deadline_ && !al_request_pending_) {
        fail_startup(0, events);
      }
      break;
    case StartupPhase::kSafeOp: {
      // OP once SYNC0 runs and the master's t_k sits on the slaves' SYNC0 (when it can be steered).
      const bool sync_running = t_k > diag_.sync0_start_ns + params_.period_ns;
      const bool locked = time_base_ == nullptr || std::abs(lock_.last_error_ns()) < static_cast<double>(params_.dc_lock_threshold_ns);
      locked_cycles_ = locked && fresh_ ? locked_cycles_ + 1 : 0;
      if (sync_running && locked_cycles_ >= params_.dc_lock_cycles) {
        al_request_ = AlState::kOp;
        al_request_pending_ = true;
        phase_ = StartupPhase::kOpRequested;
        phase_deadline_ = cycle_ + static_cast<std::uint64_t>(params_.state_timeout_ns / params_.period_ns);
      } else if (cycle_ > phase_deadline_) {
        events.post(rt::Severity::kFault, rt::EventCode::kDcPhaseError, -1, lock_.last_error_ns(),
                    static_cast<double>(params_.dc_lock_threshold_ns));
        phase_ = StartupPhase::kFailed;
      }
      break;
    }
    default: break;
  }
}

BusStatus EthercatBus::receive(rt::Nanos t_k, ProcessImage& image, EventSink& events) noexcept {
  if (ack_requested_.exchange(false, std::memory_order_relaxed)) {
    diag_.lost_fault = diag_.wkc_fault = diag_.link_down = diag_.state_fault = false;
    diag_.lost_in_row = diag_.wkc_errors_in_row = 0;
  }
  returned_ = false;
  fresh_ = false;
  std::size_t len = 0;
  rt::Nanos rx_ns = 0;
  for (std::size_t k = 0; k < kMaxFramesPerReceive && port_->receive(rx_.data(), rx_.size(), len, rx_ns); ++k) {
    ParsedFrame f;
    const FrameError err = parse_frame(rx_.data(), len, f);
    if (err != FrameError::kNone) {
      ++diag_.bad_frames[static_cast<std::size_t>(err)];
      continue;
    }
    const bool ours = in_flight_ && f.count == sent_count_ && f.datagram[0].index == frame_index_ &&
                      f.datagram[0].cmd == Command::kFrmw;
    if (!ours) {
      ++diag_.foreign_frames;  // a late frame of an earlier cycle, or not ours at all
      continue;
    }
    in_flight_ = false;
    rx_master_ = time_base_ != nullptr ? time_base_->to_master(rx_ns) : rx_ns;
    process_frame(f, events);
  }
  bool degraded = false;
  if (in_flight_) {
    // The frame sent last cycle is not back a whole period later: lost on the wire, or at a slave.
    in_flight_ = false;
    ++diag_.frames_lost;
    ++diag_.lost_in_row;
    // What start-up asked for in that frame never arrived: ask again.
    for (std::size_t j = 0; j < sent_count_; ++j) {
      if (sent_[j].slot == Slot::kSyncActivate && phase_ == StartupPhase::kSync0Requested) phase_ = StartupPhase::kPreOp;
      if (sent_[j].slot == Slot::kAlControl) al_request_pending_ = true;
    }
    diag_.max_lost_in_row = std::max(diag_.max_lost_in_row, diag_.lost_in_row);
    degraded = true;
    if (!diag_.link_down && !port_->link_up()) {
      diag_.link_down = true;
      events.post(rt::Severity::kFault, rt::EventCode::kLinkDown, -1);
    }
    if (diag_.lost_in_row >= params_.lost_frame_limit && !diag_.lost_fault) {
      diag_.lost_fault = true;
      events.post(rt::Severity::kFault, rt::EventCode::kFrameLost, -1, static_cast<double>(diag_.lost_in_row),
                  static_cast<double>(params_.lost_frame_limit));
    }
  } else if (returned_) {
    diag_.lost_in_row = 0;
  }
  if (returned_) advance_startup(t_k, events);
  if (returned_ && phase_ == StartupPhase::kOperational && !diag_.state_fault) {
    for (std::size_t i = 0; i < axis_count_; ++i) {
      const std::uint16_t st = diag_.al_status[i];
      if (al_state_of(st) != AlState::kOp || (st & kAlErrorFlag) != 0) {
        diag_.state_fault = true;
        std::uint8_t raw[4];
        put_u16(raw, st);
        put_u16(raw + 2, diag_.al_code[i]);
        events.post(rt::Severity::kFault, rt::EventCode::kSlaveStateChange, static_cast<int>(i), static_cast<double>(st),
                    static_cast<double>(diag_.al_code[i]), raw, 4);
        break;
      }
    }
  }
  if (time_base_ != nullptr) diag_.rate_ppm = lock_.integrator_rate() * 1e6;

  bool fault = diag_.lost_fault || diag_.wkc_fault || diag_.state_fault || diag_.link_down || phase_ == StartupPhase::kFailed;
  image.axis_count = axis_count_;
  const rt::Nanos T = params_.period_ns;
  for (std::size_t i = 0; i < axis_count_; ++i) {
    Axis& a = axes_[i];
    AxisFeedback& fb = image.feedback[i];
    if (fresh_) {
      fb.position_rad = a.scaling.counts_to_rad(a.in.position);
      fb.velocity_rad_s = a.scaling.counts_s_to_rad_s(a.in.velocity);
      fb.torque_nm = a.scaling.permille_to_nm(a.in.torque);
      fb.statusword = a.in.statusword;
      fb.mode_display = cia402::decode_mode(a.in.mode_display);
      fb.error_code = a.in.error_code;
      fb.received_ns = rx_master_;
      // The drive latched its inputs at the last SYNC0 before the frame passed it.
      const rt::Nanos s0 = diag_.sync0_start_ns;
      fb.sample_time_ns = s0 != 0 && tx_master_ >= s0 ? s0 + (tx_master_ - s0) / T * T : tx_master_;
    }
    fb.fresh = fresh_ && !fault;
    const cia402::DriveState s = cia402::decode_state(a.in.statusword);
    const bool drive_fault = a.has_data && (s == cia402::DriveState::kFault || s == cia402::DriveState::kFaultReactionActive);
    if (drive_fault && !a.fault_reported) {
      events.post(rt::Severity::kFault, rt::EventCode::kDriveFault, static_cast<int>(i), static_cast<double>(a.in.statusword),
                  static_cast<double>(a.in.error_code));
    }
    a.fault_reported = drive_fault;
    fault = fault || drive_fault;
  }
  if (fault) return BusStatus::kFault;
  // Inputs flow from SAFE-OP on, but outputs only act in OP: until then the bus is not ready
  // (the daemon's READY counts kOk cycles only).
  return degraded || !fresh_ || phase_ != StartupPhase::kOperational ? BusStatus::kDegraded : BusStatus::kOk;
}

BusStatus EthercatBus::transmit(rt::Nanos t_k, const ProcessImage& image, EventSink& /*events*/) noexcept {
  if (!activated_) return BusStatus::kFault;
  ++cycle_;
  sent_count_ = 0;
  const auto note = [this](int at, Slot s, std::size_t axis) {
    if (at >= 0) sent_[sent_count_++] = {s, static_cast<std::uint8_t>(axis)};
    return at >= 0;
  };
  tx_.begin(port_->mac());
  const std::uint8_t idx = ++frame_index_;
  bool ok = note(tx_.add(Command::kFrmw, idx, physical_address(slaves_[0].station, reg::kDcSystemTime), 8), Slot::kDc, 0);
  for (std::size_t i = 0; i < axis_count_; ++i) {
    const Axis& a = axes_[i];
    const AxisCommand& c = image.command[i];
    RawOutputs o;
    o.controlword = c.controlword;
    o.mode = static_cast<std::int8_t>(c.mode);
    o.target_position = a.scaling.rad_to_counts(c.target_position_rad);
    o.target_velocity = a.scaling.rad_s_to_counts_s(c.target_velocity_rad_s);
    o.target_torque = a.scaling.nm_to_permille(c.target_torque_nm);
    a.rx.pack(o, image_.data() + a.out_offset);
  }
  // The input part goes out zeroed: the slaves write their inputs into it.
  std::memset(image_.data() + out_bytes_, 0, image_bytes_ - out_bytes_);
  ok = note(tx_.add(Command::kLrw, idx, params_.logical_base, static_cast<std::uint16_t>(image_bytes_), image_.data()),
            Slot::kImage, 0) && ok;
  for (std::size_t i = 0; i < axis_count_; ++i) {
    ok = note(tx_.add(Command::kFprd, idx, physical_address(slaves_[i].station, reg::kAlStatus), kAlReadBytes),
              Slot::kAlStatus, i) && ok;
  }
  if (phase_ == StartupPhase::kPreOp) {
    // SYNC0 on one of our own t_k, far enough ahead that every slave has it first; the same
    // system time for all, so one broadcast each.
    const rt::Nanos lead = (params_.sync0_lead_ns + params_.period_ns - 1) / params_.period_ns * params_.period_ns;
    diag_.sync0_start_ns = t_k + std::max(lead, 4 * params_.period_ns) + params_.sync0_shift_ns;
    std::uint8_t b[8] = {};
    ok = note(tx_.add(Command::kBwr, idx, physical_address(0, reg::kDcActivation), 1, b), Slot::kSyncStop, 0) && ok;
    put_u64(b, static_cast<std::uint64_t>(diag_.sync0_start_ns));
    ok = note(tx_.add(Command::kBwr, idx, physical_address(0, reg::kDcStartTime), 8, b), Slot::kSyncStart, 0) && ok;
    put_u32(b, static_cast<std::uint32_t>(params_.period_ns));
    ok = note(tx_.add(Command::kBwr, idx, physical_address(0, reg::kDcSync0CycleTime), 4, b), Slot::kSyncCycle, 0) && ok;
    b[0] = 0x03;  // cyclic operation + SYNC0
    ok = note(tx_.add(Command::kBwr, idx, physical_address(0, reg::kDcActivation), 1, b), Slot::kSyncActivate, 0) && ok;
    phase_ = StartupPhase::kSync0Requested;
  }
  if (al_request_pending_) {
    std::uint8_t b[2];
    put_u16(b, static_cast<std::uint16_t>(al_request_));
    if (note(tx_.add(Command::kBwr, idx, physical_address(0, reg::kAlControl), 2, b), Slot::kAlControl, 0)) {
      al_request_pending_ = false;
    }
  }
  for (std::size_t i = 0; i < axis_count_; ++i) {
    Axis& a = axes_[i];
    if (!a.mailbox_full) continue;
    const MailboxLayout& m = slaves_[i].mailbox;
    // Reading SM1 whole frees it; if the frame is full, the next cycle asks again.
    if (note(tx_.add(Command::kFprd, idx, physical_address(slaves_[i].station, m.in_start), m.in_size), Slot::kMailbox, i)) {
      a.mailbox_full = false;
    }
  }
  const std::size_t len = tx_.finish();
  tx_mono_ = mono_->now();
  tx_master_ = time_base_ != nullptr ? time_base_->to_master(tx_mono_) : tx_mono_;
  const bool sent = port_->send(tx_.bytes(), len);
  // The kernel's stamp of the frame going out, when the port has one: what the DC lock pairs with
  // the reference clock's reading. Without it, our own stamp just before the send.
  if (rt::Nanos stamped = 0; sent && port_->last_send_ns(stamped)) {
    tx_mono_ = stamped;
    tx_master_ = time_base_ != nullptr ? time_base_->to_master(tx_mono_) : tx_mono_;
  }
  ++diag_.frames_sent;
  // A frame that could not be handed over counts as lost when the next cycle looks for it.
  in_flight_ = true;
  if (!sent) frame_index_ = static_cast<std::uint8_t>(frame_index_ + 1);
  return ok && sent ? BusStatus::kOk : BusStatus::kDegraded;
}

}  // namespace motion::drivers::ethercat
