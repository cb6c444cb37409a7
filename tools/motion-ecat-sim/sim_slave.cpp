#include "tools/motion-ecat-sim/sim_slave.hpp"

#include <algorithm>
#include <cstring>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/dc_delay.hpp"
#include "drivers/ethercat/registers.hpp"

namespace motion::ecatsim {

using namespace drivers::ethercat;

namespace {
bool overlaps(std::uint64_t a, std::uint64_t alen, std::uint64_t b, std::uint64_t blen) {
  return a < b + blen && b < a + alen;
}
bool covers(std::uint64_t a, std::uint64_t alen, std::uint64_t addr) { return addr >= a && addr < a + alen; }
// Whatever the master configured, no access leaves the ESC's 64 KiB.
bool in_memory(std::uint64_t start, std::uint64_t len) { return start + len <= 0x10000; }
constexpr std::uint8_t kErrorRegisterGeneric = 0x01;
constexpr std::uint32_t kMinSync0CycleNs = 10'000;
constexpr int kMaxSync0CatchUp = 1000;
constexpr std::size_t kMailboxQueue = 8;
}  // namespace

SimSlave::SimSlave(const SlaveIdentity& id, const drivers::cia402::DrivePlantParams& plant, double drift_ppm, rt::Nanos now)
    : sii_(build_sii_image(id)), app_(id, plant), coe_(app_, kMailboxSize), clock_(drift_ppm, now) {
  mem_[reg::kType] = 0x11;
  mem_[reg::kRevision] = 0x01;
  mem_[reg::kFmmuCount] = 8;
  mem_[reg::kSyncManagerCount] = 8;
  mem_[reg::kRamSize] = 8;
  mem_[reg::kPortDescriptor] = 0x0F;  // ports 0 and 1: MII
  put_u16(&mem_[reg::kFeatures], feature::kDistributedClocks | feature::kDc64Bit);
  put_u16(&mem_[reg::kWatchdogDivider], 2498);
  put_u16(&mem_[reg::kWatchdogProcessData], 1000);  // 100 ms
  set_al(AlState::kInit, al_code::kNoError, false);
  app_.power_up(now);
}

std::uint16_t SimSlave::station() const noexcept { return get_u16(&mem_[reg::kStationAddress]); }

SimSlave::SyncManager SimSlave::sm(unsigned n) const noexcept {
  const std::uint8_t* p = &mem_[reg::sync_manager(n)];
  return {get_u16(p), get_u16(p + 2), p[4], (p[6] & 0x01) != 0};
}

bool SimSlave::sm_active_for_process_data(unsigned n) const noexcept {
  const SyncManager s = sm(n);
  if (!s.enabled || s.length == 0) return false;
  // The firmware keeps SM2 (outputs) closed until OP and SM3 (inputs) until SAFE-OP.
  return n == 2 ? state_ == AlState::kOp : (state_ == AlState::kSafeOp || state_ == AlState::kOp);
}

void SimSlave::set_al(AlState s, std::uint16_t code, bool error) noexcept {
  state_ = s;
  al_error_ = error;
  put_u16(&mem_[reg::kAlStatus], static_cast<std::uint16_t>(static_cast<std::uint16_t>(s) | (error ? kAlErrorFlag : 0)));
  put_u16(&mem_[reg::kAlStatusCode], code);
}

bool SimSlave::read(std::uint16_t addr, std::uint8_t* out, std::uint16_t len, rt::Nanos t) noexcept {
  if (!in_memory(addr, len)) return false;
  const SyncManager m0 = sm(0), m1 = sm(1), m3 = sm(3);
  if (m0.enabled && overlaps(addr, len, m0.start, m0.length)) return false;  // the master's own mailbox: write only
  if (m1.enabled && overlaps(addr, len, m1.start, m1.length)) {
    if (!mbx_in_full_) return false;
    std::memcpy(out, &mem_[addr], len);
    if (covers(addr, len, m1.start + m1.length - 1u)) mbx_in_full_ = false;  // the last byte frees it
    return true;
  }
  if (m3.enabled && m3.length > 0 && overlaps(addr, len, m3.start, m3.length)) {
    if (!sm_active_for_process_data(3)) return false;
    for (std::uint16_t i = 0; i < len; ++i) {
      const std::uint32_t a = addr + i;
      out[i] = covers(m3.start, m3.length, a) && a - m3.start < inputs_.size() ? inputs_[a - m3.start] : mem_[a];
    }
    return true;
  }
  if (addr < reg::kProcessRam) {
    // Registers whose value is made when read.
    for (unsigned n = 0; n < 8; ++n) {
      const SyncManager s = sm(n);
      std::uint8_t st = 0;
      if (n == 0 && mbx_out_full_) st |= kSmStatusMailboxFull;
      if (n == 1 && mbx_in_full_) st |= kSmStatusMailboxFull;
      mem_[reg::sync_manager(n) + 5u] = s.enabled ? st : 0;
    }
    put_u64(&mem_[reg::kDcSystemTime], clock_.system(t));
    put_u32(&mem_[reg::kDcSystemTimeDifference], encode_system_time_difference(clock_.difference_ns()));
    put_u64(&mem_[reg::kDcStartTime], next_sync0_);
  }
  std::memcpy(out, &mem_[addr], len);
  return true;
}

bool SimSlave::write(std::uint16_t addr, const std::uint8_t* in, std::uint16_t len, rt::Nanos t, rt::Nanos return_t) noexcept {
  if (!in_memory(addr, len)) return false;
  const SyncManager m0 = sm(0), m1 = sm(1), m2 = sm(2);
  if (m1.enabled && overlaps(addr, len, m1.start, m1.length)) return false;
  if (m0.enabled && overlaps(addr, len, m0.start, m0.length)) {
    if (mbx_out_full_) return false;  // the previous message is not read yet: the master retries
    std::memcpy(&mem_[addr], in, len);
    if (covers(addr, len, m0.start + m0.length - 1u)) mbx_out_full_ = true;
    return true;
  }
  if (m2.enabled && m2.length > 0 && overlaps(addr, len, m2.start, m2.length)) {
    if (!sm_active_for_process_data(2)) return false;
    for (std::uint16_t i = 0; i < len; ++i) {
      const std::uint32_t a = addr + i;
      if (covers(m2.start, m2.length, a) && a - m2.start < outputs_.size()) outputs_[a - m2.start] = in[i];
    }
    outputs_written_ = true;
    last_output_write_ = t;
    return true;
  }
  std::memcpy(&mem_[addr], in, len);
  if (addr >= reg::kProcessRam) return true;
  const auto hit = [&](std::uint16_t r) { return covers(addr, len, r); };
  if (hit(reg::kAlControl)) {
    al_control_ = get_u16(&mem_[reg::kAlControl]);
    al_request_ = true;
  }
  if (hit(reg::kSiiControl) && (get_u16(&mem_[reg::kSiiControl]) & sii_control::kReadCommand) != 0) {
    // The EEPROM answers at once: two words into the data register, busy already clear.
    const std::uint32_t w = get_u32(&mem_[reg::kSiiAddress]);
    for (std::uint32_t k = 0; k < 4; ++k) put_u16(&mem_[reg::kSiiData + 2 * k], w + k < sii_.size() ? sii_[w + k] : 0xFFFF);
    put_u16(&mem_[reg::kSiiControl], 0);
  }
  if (hit(reg::kDcReceiveTime0)) {
    put_u32(&mem_[reg::kDcReceiveTime0], static_cast<std::uint32_t>(clock_.local(t)));
    put_u32(&mem_[reg::kDcReceiveTime0 + 4], return_t != 0 ? static_cast<std::uint32_t>(clock_.local(return_t)) : 0);
    put_u64(&mem_[reg::kDcReceiveTimeEpu], clock_.local(t));
  }
  if (hit(reg::kDcSystemTime)) clock_.on_reference(get_u64(&mem_[reg::kDcSystemTime]), t);
  if (hit(reg::kDcSystemTimeOffset)) clock_.set_offset(get_u64(&mem_[reg::kDcSystemTimeOffset]));
  if (hit(reg::kDcSystemTimeDelay)) clock_.set_delay(get_u32(&mem_[reg::kDcSystemTimeDelay]));
  if (hit(reg::kDcActivation)) {
    const std::uint8_t act = mem_[reg::kDcActivation];
    // Like an ESC's SYNC unit, no cycle shorter than kMinSync0Cycle (the AL state machine then
    // refuses SAFE-OP for a DC-synchronous drive).
    sync0_running_ = (act & 0x03) == 0x03 && get_u32(&mem_[reg::kDcSync0CycleTime]) >= kMinSync0CycleNs;
    if (sync0_running_) next_sync0_ = get_u64(&mem_[reg::kDcStartTime]);
  }
  return true;
}

void SimSlave::logical(DatagramView& d, rt::Nanos t, bool do_read, bool do_write) noexcept {
  if (ignore_logical) return;
  bool did_read = false, did_write = false;
  for (unsigned n = 0; n < 16; ++n) {
    const std::uint8_t* f = &mem_[reg::fmmu(n)];
    if ((f[12] & 0x01) == 0) continue;
    const std::uint32_t lstart = get_u32(f);
    const std::uint16_t flen = get_u16(f + 4);
    const std::uint16_t phys = get_u16(f + 8);
    const std::uint8_t type = f[11];
    if (!overlaps(lstart, flen, d.address, d.length)) continue;
    const std::uint64_t from = std::max<std::uint64_t>(lstart, d.address);
    const std::uint64_t to = std::min<std::uint64_t>(std::uint64_t{lstart} + flen, std::uint64_t{d.address} + d.length);
    if (!in_memory(phys + (from - lstart), to - from)) continue;
    const auto p = static_cast<std::uint16_t>(phys + (from - lstart));
    std::uint8_t* data = d.data + (from - d.address);
    const auto len = static_cast<std::uint16_t>(to - from);
    if ((type & fmmu_type::kRead) != 0 && do_read) did_read = read(p, data, len, t) || did_read;
    if ((type & fmmu_type::kWrite) != 0 && do_write) did_write = write(p, data, len, t, 0) || did_write;
  }
  std::uint16_t inc = 0;
  if (d.cmd == Command::kLrw) inc = static_cast<std::uint16_t>((did_read ? wkc_read : 0) + (did_write ? 2 : 0));
  else if (did_read || did_write) inc = 1;
  d.set_wkc(static_cast<std::uint16_t>(d.wkc() + inc));
}

void SimSlave::process(DatagramView& d, rt::Nanos t, rt::Nanos return_t) noexcept {
  const std::uint16_t adp = d.adp(), ado = d.ado();
  const auto bump_adp = [&] { d.set_address(physical_address(static_cast<std::uint16_t>(adp + 1), ado)); };
  std::uint8_t tmp[kMaxDatagramData];
  const auto rd = [&]() { return read(ado, d.data, d.length, t); };
  const auto wr = [&]() { return write(ado, d.data, d.length, t, return_t); };
  std::uint16_t inc = 0;
  switch (d.cmd) {
    case Command::kNop: return;
    case Command::kAprd: case Command::kApwr: case Command::kAprw:
    case Command::kFprd: case Command::kFpwr: case Command::kFprw: {
      const bool auto_inc = d.cmd == Command::kAprd || d.cmd == Command::kApwr || d.cmd == Command::kAprw;
      const bool me = auto_inc ? adp == 0 : adp == station();
      if (auto_inc) bump_adp();
      if (!me) return;
      if (d.cmd == Command::kAprd || d.cmd == Command::kFprd) inc = rd() ? 1 : 0;
      else if (d.cmd == Command::kApwr || d.cmd == Command::kFpwr) inc = wr() ? 1 : 0;
      else {
        std::memcpy(tmp, d.data, d.length);
        const bool r = rd();
        const bool w = write(ado, tmp, d.length, t, return_t);
        inc = static_cast<std::uint16_t>((r ? 1 : 0) + (w ? 2 : 0));
      }
      break;
    }
    case Command::kBrd: case Command::kBrw: {
      std::memcpy(tmp, d.data, d.length);
      if (d.cmd == Command::kBrw) {
        const bool w = write(ado, tmp, d.length, t, return_t);
        inc = w ? 2 : 0;
      }
      std::uint8_t got[kMaxDatagramData];
      if (read(ado, got, d.length, t)) {
        for (std::uint16_t i = 0; i < d.length; ++i) d.data[i] = static_cast<std::uint8_t>(tmp[i] | got[i]);
        inc = static_cast<std::uint16_t>(inc + 1);
      }
      bump_adp();
      break;
    }
    case Command::kBwr:
      inc = wr() ? 1 : 0;
      bump_adp();
      break;
    case Command::kLrd: logical(d, t, true, false); return;
    case Command::kLwr: logical(d, t, false, true); return;
    case Command::kLrw: logical(d, t, true, true); return;
    case Command::kArmw:
    case Command::kFrmw: {
      const bool me = d.cmd == Command::kArmw ? adp == 0 : adp == station();
      if (d.cmd == Command::kArmw) bump_adp();
      inc = (me ? rd() : wr()) ? 1 : 0;
      break;
    }
  }
  d.set_wkc(static_cast<std::uint16_t>(d.wkc() + inc));
}

void SimSlave::request_state(std::uint16_t control) {
  const auto target = static_cast<AlState>(control & 0x0F);
  if (al_error_) {
    if ((control & kAlAcknowledge) == 0) return;  // an error indication stays until acknowledged
    set_al(state_, al_code::kNoError, false);
  }
  if (target == state_) return;
  const AlState from = state_;
  std::uint16_t code = 0;
  switch (target) {
    case AlState::kInit: break;
    case AlState::kPreOp: {
      if (from == AlState::kInit) {
        const SyncManager a = sm(0), b = sm(1);
        if (!a.enabled || !b.enabled || a.start != kMailboxOutStart || a.length != kMailboxSize ||
            b.start != kMailboxInStart || b.length != kMailboxSize || (a.control & 0x0F) != 0x06 ||
            (b.control & 0x0F) != 0x02) {
          code = al_code::kInvalidMailboxConfig;
        }
      }
      break;
    }
    case AlState::kSafeOp:
      if (from == AlState::kPreOp) {
        const SyncManager o = sm(2), i = sm(3);
        if (!o.enabled || !i.enabled || o.start != kOutputsStart || i.start != kInputsStart) {
          code = al_code::kInvalidSyncManagerConfig;
        } else {
          code = app_.prepare_process_data(o.length, i.length, sync0_running_, get_u32(&mem_[reg::kDcSync0CycleTime]));
        }
      } else if (from != AlState::kOp) {
        code = al_code::kInvalidStateChange;
      }
      break;
    case AlState::kOp:
      if (from != AlState::kSafeOp) code = al_code::kInvalidStateChange;
      break;
    case AlState::kBoot: code = al_code::kBootstrapNotSupported; break;
    default: code = al_code::kUnknownState; break;
  }
  if (code != 0) {
    set_al(from, code, true);
    return;
  }
  if (from == AlState::kOp) app_.outputs_lost();
  if (target == AlState::kOp) last_output_write_ = 0;
  set_al(target, al_code::kNoError, false);
}

void SimSlave::mailbox_send(std::vector<std::uint8_t> msg) {
  mbx_counter_ = static_cast<std::uint8_t>(mbx_counter_ % 7 + 1);
  if (msg.size() >= 6) msg[5] = static_cast<std::uint8_t>((msg[5] & 0x0F) | (mbx_counter_ << 4));
  // The firmware keeps a few messages behind SM1; a master that never reads loses the newest.
  if (mbx_queue_.size() < kMailboxQueue) mbx_queue_.push_back(std::move(msg));
  refill_mailbox_in();
}

void SimSlave::refill_mailbox_in() noexcept {
  const SyncManager m1 = sm(1);
  if (mbx_in_full_ || mbx_queue_.empty() || !m1.enabled || !in_memory(m1.start, m1.length)) return;
  const std::vector<std::uint8_t>& m = mbx_queue_.front();
  std::memset(&mem_[m1.start], 0, m1.length);
  std::memcpy(&mem_[m1.start], m.data(), std::min<std::size_t>(m.size(), m1.length));
  mbx_queue_.pop_front();
  mbx_in_full_ = true;
}

void SimSlave::after_frame(rt::Nanos now) {
  if (al_request_) {
    al_request_ = false;
    request_state(al_control_);
  }
  if (mbx_out_full_) {
    const SyncManager m0 = sm(0);
    mbx_out_full_ = false;
    std::vector<std::uint8_t> r = in_memory(m0.start, m0.length) ? coe_.on_message(&mem_[m0.start], m0.length)
                                                                 : std::vector<std::uint8_t>{};
    if (!r.empty()) mailbox_send(std::move(r));
  }
  if (pending_emcy_) {
    pending_emcy_ = false;
    mailbox_send(CoeServer::emergency(emcy_code_, kErrorRegisterGeneric, 0));
  }
  refill_mailbox_in();
  tick(now);
}

void SimSlave::run_sync0_until(rt::Nanos now, std::vector<rt::Nanos>* log) {
  const std::uint32_t cycle = get_u32(&mem_[reg::kDcSync0CycleTime]);
  if (!sync0_running_ || cycle < kMinSync0CycleNs) return;
  std::uint8_t fresh_inputs[256];
  for (int n = 0;; ++n) {
    const rt::Nanos at = clock_.mono_at_system(next_sync0_);
    if (at > now) break;
    if (n == kMaxSync0CatchUp) {
      // Asleep for longer than the drive model should replay: the missed pulses are skipped.
      const std::uint64_t sys = clock_.system(now);
      next_sync0_ += (sys - next_sync0_) / cycle * cycle + cycle;
      break;
    }
    const bool op = state_ == AlState::kOp && outputs_written_;
    app_.on_sync0(at, op ? outputs_.data() : nullptr, fresh_inputs);
    std::memcpy(inputs_.data(), fresh_inputs, std::min<std::size_t>(app_.tx_length(), inputs_.size()));
    if (log != nullptr) log->push_back(at);
    next_sync0_ += cycle;
    ++sync0_count_;
  }
}

void SimSlave::tick(rt::Nanos now) {
  const SyncManager m2 = sm(2);
  const rt::Nanos wd = static_cast<rt::Nanos>(get_u16(&mem_[reg::kWatchdogProcessData])) *
                       (get_u16(&mem_[reg::kWatchdogDivider]) + 2) * 40;
  if (state_ == AlState::kOp && (m2.control & 0x40) != 0 && wd > 0) {
    if (last_output_write_ == 0) last_output_write_ = now;
    if (now - last_output_write_ > wd) {
      app_.outputs_lost();
      set_al(AlState::kSafeOp, al_code::kSyncManagerWatchdog, true);
    }
  }
}

void SimSlave::force_state(AlState s, std::uint16_t code) {
  if (state_ == AlState::kOp && s != AlState::kOp) app_.outputs_lost();
  set_al(s, code, code != 0);
}

void SimSlave::drive_fault(std::uint16_t emcy_code) {
  app_.raise_fault(emcy_code);
  emcy_code_ = emcy_code;
  pending_emcy_ = true;
}

}  // namespace motion::ecatsim
