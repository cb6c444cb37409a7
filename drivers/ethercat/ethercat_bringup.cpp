// EthercatBus::activate(): from power-on to PRE-OP with everything configured (ETG.1000.6 start-up
// sequence); the cycle takes it on from there.
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/dc_delay.hpp"
#include "drivers/ethercat/ethercat_bus.hpp"
#include "drivers/ethercat/registers.hpp"
#include "drivers/ethercat/sdo_client.hpp"
#include "drivers/ethercat/sii_reader.hpp"
#include "rt/clock.hpp"

namespace motion::drivers::ethercat {
namespace {

constexpr std::uint16_t kFirstStation = 0x1001;

std::string hex(std::uint32_t v, int digits = 8) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*X", digits, v);
  return b;
}

}  // namespace

void EthercatBus::scan_and_address() {
  const std::string bus = "ethercat bus " + params_.name + " on " + params_.interface;
  std::uint8_t rx[kMaxFrameBytes];
  std::size_t len = 0;
  rt::Nanos t = 0;
  while (port_->receive(rx, sizeof rx, len, t)) {
  }
  std::uint8_t type = 0;
  const std::uint16_t found = transport_->brd(reg::kType, &type, 1);
  if (found != axis_count_) {
    throw std::runtime_error(bus + ": found " + std::to_string(found) + " slave(s), the configuration has " +
                             std::to_string(axis_count_) + "; nothing was configured");
  }
  // Every slave to INIT (acknowledging old errors), every FMMU and SyncManager off, DC off, SII
  // owned by EtherCAT: a known start whatever the segment did before.
  std::uint8_t b[256] = {};
  put_u16(b, static_cast<std::uint16_t>(static_cast<std::uint16_t>(AlState::kInit) | kAlAcknowledge));
  transport_->bwr(reg::kAlControl, b, 2);
  std::fill(std::begin(b), std::end(b), 0);
  transport_->bwr(reg::kFmmu0, b, 256);
  transport_->bwr(reg::kSyncManager0, b, 128);
  transport_->bwr(reg::kDcActivation, b, 1);
  transport_->bwr(reg::kSiiConfig, b, 1);
  for (std::uint16_t p = 0; p < axis_count_; ++p) {
    EthercatSlave& s = slaves_[p];
    s.position = p;
    s.station = static_cast<std::uint16_t>(kFirstStation + p);
    std::uint8_t a[2];
    put_u16(a, s.station);
    if (transport_->apwr(p, reg::kStationAddress, a, 2) != 1) {
      throw std::runtime_error(bus + ": slave at position " + std::to_string(p) + " did not take its station address");
    }
    std::uint8_t back[2] = {};
    transport_->read_checked(s.station, reg::kStationAddress, back, 2, bus + ": station address of position " + std::to_string(p));
    if (get_u16(back) != s.station) throw std::runtime_error(bus + ": station address of position " + std::to_string(p) + " did not stick");
  }
  request_state(AlState::kInit);
}

void EthercatBus::read_slave_information(std::size_t i) {
  const EthercatAxisParams& a = params_.axes[i];
  EthercatSlave& s = slaves_[i];
  const std::string who = "ethercat bus " + params_.name + ": slave at position " + std::to_string(s.position);
  const std::vector<std::uint16_t> words = read_sii(*transport_, s.station, params_.frame_timeout_ns * 10);
  s.sii = parse_sii(words);
  if (!s.sii.checksum_ok) throw std::runtime_error(who + ": SII checksum error");
  const bool vendor_ok = a.vendor_id == 0 || a.vendor_id == s.sii.vendor_id;
  const bool product_ok = a.product_code == 0 || a.product_code == s.sii.product_code;
  if (!vendor_ok || !product_ok) {
    throw std::runtime_error(who + " is vendor " + hex(s.sii.vendor_id) + " product " + hex(s.sii.product_code) +
                             ", but " + (a.origin.empty() ? std::string("the configuration") : a.origin) + " expects vendor " +
                             hex(a.vendor_id) + " product " + hex(a.product_code) + " for axis '" + a.name +
                             "'; the slave was refused and nothing was configured");
  }
  if ((s.sii.mailbox_protocols & sii::kMailboxCoe) == 0 || s.sii.rx_mailbox_size == 0 || s.sii.tx_mailbox_size == 0) {
    throw std::runtime_error(who + ": no CoE mailbox in its SII (a CiA 402 drive needs one)");
  }
  s.mailbox = {s.sii.rx_mailbox_offset, s.sii.rx_mailbox_size, s.sii.tx_mailbox_offset, s.sii.tx_mailbox_size};
  // The process data SyncManagers' addresses come from the SII's SyncManager category.
  for (const SiiSyncManager& sm : s.sii.sync_managers) {
    if (sm.type == 3 && s.sm2_start == 0) s.sm2_start = sm.start;
    if (sm.type == 4 && s.sm3_start == 0) s.sm3_start = sm.start;
  }
  if (s.sm2_start == 0 || s.sm3_start == 0) throw std::runtime_error(who + ": its SII names no process data SyncManagers");
}

void EthercatBus::request_state(AlState target) {
  const std::string bus = "ethercat bus " + params_.name;
  std::uint8_t b[2];
  put_u16(b, static_cast<std::uint16_t>(target));
  for (const EthercatSlave& s : slaves_) transport_->write_checked(s.station, reg::kAlControl, b, 2, bus + ": AL control");
  const rt::Nanos deadline = mono_->now() + params_.state_timeout_ns;
  for (std::size_t i = 0; i < axis_count_; ++i) {
    const EthercatSlave& s = slaves_[i];
    for (;;) {
      std::uint8_t st[6] = {};
      transport_->read_checked(s.station, reg::kAlStatus, st, 6, bus + ": AL status");
      const std::uint16_t status = get_u16(st);
      const std::uint16_t code = get_u16(st + 4);
      diag_.al_status[i] = status;
      diag_.al_code[i] = code;
      if ((status & kAlErrorFlag) != 0) {
        throw std::runtime_error(bus + ": slave at position " + std::to_string(s.position) + " refused " +
                                 al_state_name(target) + ": it is in " + al_state_name(al_state_of(status)) +
                                 " with AL status code " + hex(code, 4) + " (" + al_status_code_text(code) + ")");
      }
      if (al_state_of(status) == target) break;
      if (mono_->now() > deadline) {
        throw std::runtime_error(bus + ": slave at position " + std::to_string(s.position) + " did not reach " +
                                 al_state_name(target) + " within " +
                                 std::to_string(params_.state_timeout_ns / rt::kNanosPerMilli) + " ms (still " +
                                 al_state_name(al_state_of(status)) + ")");
      }
    }
  }
}

void EthercatBus::configure_mailbox(std::size_t i) {
  const EthercatSlave& s = slaves_[i];
  const std::string what = "ethercat bus " + params_.name + ": mailbox SyncManagers of position " + std::to_string(s.position);
  std::uint8_t sm[16] = {};
  put_u16(sm, s.mailbox.out_start);
  put_u16(sm + 2, s.mailbox.out_size);
  sm[4] = sm_control::kMailboxOut;
  sm[6] = 1;
  put_u16(sm + 8, s.mailbox.in_start);
  put_u16(sm + 10, s.mailbox.in_size);
  sm[12] = sm_control::kMailboxIn;
  sm[14] = 1;
  transport_->write_checked(s.station, reg::sync_manager(0), sm, 16, what);
}

void EthercatBus::configure_pdos(std::size_t i) {
  const EthercatAxisParams& a = params_.axes[i];
  const Axis& ax = axes_[i];
  MailboxClient mbx(*transport_, slaves_[i].station, slaves_[i].mailbox, params_.sdo_timeout_ns);
  while (mbx.drain_one()) {
  }
  CoeSdoClient sdo(mbx);
  try {
    // Assignment off, mapping written, assignment on: the order ETG.6010 asks of a CiA 402 slave.
    sdo.write(0x1C12, 0, 0, 1);
    sdo.write(0x1C13, 0, 0, 1);
    for (const bool rx : {true, false}) {
      const std::uint16_t map = rx ? 0x1600 : 0x1A00;
      const auto entries = (rx ? ax.rx : ax.tx).mapping_entries();
      sdo.write(map, 0, 0, 1);
      for (std::size_t e = 0; e < entries.size(); ++e) sdo.write(map, static_cast<std::uint8_t>(e + 1), entries[e], 4);
      sdo.write(map, 0, entries.size(), 1);
      sdo.write(rx ? 0x1C12 : 0x1C13, 1, map, 2);
      sdo.write(rx ? 0x1C12 : 0x1C13, 0, 1, 1);
    }
    sdo.write(0x6060, 0, static_cast<std::uint8_t>(a.mode), 1);
    // Synchronisation: outputs and inputs at SYNC0 (sync type 2), cycle time = the bus period.
    sdo.write(0x1C32, 1, 2, 2);
    sdo.write(0x1C32, 2, static_cast<std::uint64_t>(params_.period_ns), 4);
    sdo.write(0x1C33, 1, 2, 2);
    sdo.write(0x1C33, 2, static_cast<std::uint64_t>(params_.period_ns), 4);
  } catch (const std::exception& e) {
    throw std::runtime_error("ethercat bus " + params_.name + ": configuring axis '" + a.name + "' (position " +
                             std::to_string(a.position) + "): " + e.what());
  }
  diag_.emergencies += mbx.emergencies().size();
}

void EthercatBus::configure_process_data(std::size_t i) {
  const EthercatSlave& s = slaves_[i];
  const Axis& ax = axes_[i];
  const std::string what = "ethercat bus " + params_.name + ": process data of position " + std::to_string(s.position);
  std::uint8_t sm[16] = {};
  put_u16(sm, s.sm2_start);
  put_u16(sm + 2, ax.rx.length());
  sm[4] = sm_control::kOutputs;
  sm[6] = 1;
  put_u16(sm + 8, s.sm3_start);
  put_u16(sm + 10, ax.tx.length());
  sm[12] = sm_control::kInputs;
  sm[14] = 1;
  transport_->write_checked(s.station, reg::sync_manager(2), sm, 16, what);
  // FMMU 0: outputs → SM2; FMMU 1: SM3 → inputs; FMMU 2: SM1's status byte → the mailbox-full bit.
  std::uint8_t f[48] = {};
  const auto fmmu = [&](std::uint8_t* p, std::uint32_t logical, std::uint16_t len, std::uint16_t phys, std::uint8_t type) {
    put_u32(p, params_.logical_base + logical);
    put_u16(p + 4, len);
    p[6] = 0;  // logical start bit
    p[7] = 7;  // logical stop bit
    put_u16(p + 8, phys);
    p[10] = 0;
    p[11] = type;
    p[12] = 1;  // active
  };
  fmmu(f, ax.out_offset, ax.rx.length(), s.sm2_start, fmmu_type::kWrite);
  fmmu(f + 16, ax.in_offset, ax.tx.length(), s.sm3_start, fmmu_type::kRead);
  fmmu(f + 32, ax.status_offset, 1, static_cast<std::uint16_t>(reg::sync_manager(1) + 5), fmmu_type::kRead);
  transport_->write_checked(s.station, reg::kFmmu0, f, sizeof f, what);
  // Process-data watchdog in 100 µs units (divider 2498: (2498 + 2) · 40 ns).
  std::uint8_t wd[2];
  put_u16(wd, 2498);
  transport_->write_checked(s.station, reg::kWatchdogDivider, wd, 2, what);
  put_u16(wd, static_cast<std::uint16_t>(std::clamp<rt::Nanos>(params_.watchdog_ns / (100 * rt::kNanosPerMicro), 1, 65535)));
  transport_->write_checked(s.station, reg::kWatchdogProcessData, wd, 2, what);
}

void EthercatBus::configure_dc() {
  const std::string bus = "ethercat bus " + params_.name;
  for (const EthercatSlave& s : slaves_) {
    std::uint8_t f[2] = {};
    transport_->read_checked(s.station, reg::kFeatures, f, 2, bus + ": ESC features");
    if ((get_u16(f) & feature::kDistributedClocks) == 0 || (get_u16(f) & feature::kDc64Bit) == 0) {
      throw std::runtime_error(bus + ": slave at position " + std::to_string(s.position) +
                               " has no 64-bit distributed clock; CSP/CSV/CST need SYNC0");
    }
  }
  // Latch the receive times: one broadcast write to 0x0900 passes every port of every slave.
  std::uint8_t z[4] = {};
  transport_->bwr(reg::kDcReceiveTime0, z, 4);
  // The master's time at the latch: the moment the frame left, on the master time base.
  const rt::Nanos latch_mono = transport_->last_tx_ns();
  const rt::Nanos latch_master = time_base_ != nullptr ? time_base_->to_master(latch_mono) : latch_mono;
  std::vector<DcLatch> latches(axis_count_);
  for (std::size_t i = 0; i < axis_count_; ++i) {
    std::uint8_t b[16];
    transport_->read_checked(slaves_[i].station, reg::kDcReceiveTime0, b, 16, bus + ": DC receive times");
    for (int p = 0; p < 4; ++p) latches[i].port_ns[static_cast<std::size_t>(p)] = get_u32(b + 4 * p);
    transport_->read_checked(slaves_[i].station, reg::kDcReceiveTimeEpu, b, 8, bus + ": DC processing unit time");
    latches[i].processing_unit_ns = get_u64(b);
  }
  const std::vector<rt::Nanos> delays = line_propagation_delays(latches);
  const std::vector<std::uint64_t> offsets = system_time_offsets(latches, delays, latch_master);
  for (std::size_t i = 0; i < axis_count_; ++i) {
    std::uint8_t b[8];
    put_u64(b, offsets[i]);
    transport_->write_checked(slaves_[i].station, reg::kDcSystemTimeOffset, b, 8, bus + ": DC offset");
    put_u32(b, static_cast<std::uint32_t>(delays[i]));
    transport_->write_checked(slaves_[i].station, reg::kDcSystemTimeDelay, b, 4, bus + ": DC delay");
    slaves_[i].dc_delay_ns = delays[i];
    slaves_[i].dc_offset = offsets[i];
  }
  // Static drift compensation: the reference clock's time, read and written to every other slave,
  // many times over before the cycle starts, so the slaves' drift loops have settled. Each answer
  // also pairs the reference's system time with our send time: a line through them is the
  // reference clock's rate and offset against CLOCK_MONOTONIC.
  const std::uint32_t n = std::max<std::uint32_t>(params_.dc_static_frames, 16);
  std::vector<double> xs, ys;
  xs.reserve(n);
  ys.reserve(n);
  const std::uint32_t ref = physical_address(slaves_[0].station, reg::kDcSystemTime);
  for (std::uint32_t k = 0; k < n; ++k) {
    std::uint8_t b[8] = {};
    const std::uint16_t wkc = transport_->exchange(Command::kFrmw, ref, b, 8);
    if (wkc != axis_count_) continue;
    xs.push_back(static_cast<double>(transport_->last_tx_ns() - latch_mono));
    ys.push_back(static_cast<double>(static_cast<std::int64_t>(get_u64(b)) - latch_master) - xs.back());
  }
  if (xs.size() < n / 2) throw std::runtime_error(bus + ": drift compensation: too few frames came back with every slave");
  // Fit y = c + r·x (reference − mono against mono) over the second half, after the first settling.
  const std::size_t from = xs.size() / 2;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(xs.size() - from);
  for (std::size_t k = from; k < xs.size(); ++k) {
    sx += xs[k];
    sy += ys[k];
    sxx += xs[k] * xs[k];
    sxy += xs[k] * ys[k];
  }
  const double den = m * sxx - sx * sx;
  const double rate = den > 0 ? (m * sxy - sx * sy) / den : 0.0;
  const double c = (sy - rate * sx) / m;
  diag_.initial_rate_ppm = rate * 1e6;
  if (time_base_ != nullptr) {
    // From here the master's time is the reference clock's system time.
    time_base_->set(latch_mono, latch_master + static_cast<rt::Nanos>(c), rate);
  }
  lock_.reset(time_base_ != nullptr ? time_base_->rate() : 0.0);
  for (std::size_t i = 0; i < axis_count_; ++i) {
    std::uint8_t b[4] = {};
    transport_->read_checked(slaves_[i].station, reg::kDcSystemTimeDifference, b, 4, bus + ": DC difference");
    slaves_[i].dc_difference_ns = decode_system_time_difference(get_u32(b));
  }
}

void EthercatBus::activate() {
  activated_ = false;
  phase_ = StartupPhase::kPreOp;
  diag_ = EthercatDiagnostics{};
  scan_and_address();
  for (std::size_t i = 0; i < axis_count_; ++i) read_slave_information(i);
  for (std::size_t i = 0; i < axis_count_; ++i) configure_mailbox(i);
  request_state(AlState::kPreOp);
  for (std::size_t i = 0; i < axis_count_; ++i) configure_pdos(i);
  for (std::size_t i = 0; i < axis_count_; ++i) configure_process_data(i);
  configure_dc();
  for (Axis& a : axes_) {
    a.has_data = a.fault_reported = a.mailbox_full = false;
    a.in = RawInputs{};
  }
  std::fill(image_.begin(), image_.end(), 0);
  in_flight_ = false;
  cycle_ = 0;
  locked_cycles_ = 0;
  sync_confirmed_ = false;
  al_request_pending_ = false;
  activated_ = true;
}

}  // namespace motion::drivers::ethercat
