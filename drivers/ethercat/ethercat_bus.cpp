#include "drivers/ethercat/ethercat_bus.hpp"

#include <set>
#include <stdexcept>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/registers.hpp"
#include "drivers/ethercat/sdo_client.hpp"

namespace motion::drivers::ethercat {
namespace {

std::string where(const EthercatBusParams& p, const EthercatAxisParams& a) {
  const std::string o = a.origin.empty() ? "bus " + p.name : a.origin;
  return o + ": axis '" + a.name + "' (position " + std::to_string(a.position) + ")";
}

}  // namespace

const char* startup_phase_name(StartupPhase p) noexcept {
  switch (p) {
    case StartupPhase::kPreOp: return "pre-op";
    case StartupPhase::kSync0Requested: return "sync0 requested";
    case StartupPhase::kSafeOpRequested: return "safe-op requested";
    case StartupPhase::kSafeOp: return "safe-op";
    case StartupPhase::kOpRequested: return "op requested";
    case StartupPhase::kOperational: return "operational";
    case StartupPhase::kFailed: return "failed";
  }
  return "?";
}

std::vector<std::pair<std::uint16_t, std::uint8_t>> EthercatBus::default_rx_objects(OperatingMode mode) {
  switch (mode) {
    case OperatingMode::kCyclicSyncVelocity: return {{0x6040, 0}, {0x6060, 0}, {0x60FF, 0}};
    case OperatingMode::kCyclicSyncTorque: return {{0x6040, 0}, {0x6060, 0}, {0x6071, 0}};
    default: return {{0x6040, 0}, {0x6060, 0}, {0x607A, 0}};
  }
}

std::vector<std::pair<std::uint16_t, std::uint8_t>> EthercatBus::default_tx_objects(OperatingMode) {
  return {{0x6041, 0}, {0x6061, 0}, {0x6064, 0}, {0x606C, 0}, {0x6077, 0}, {0x603F, 0}};
}

EthercatBus::EthercatBus(const EthercatBusParams& params, std::unique_ptr<EcatPort> port, rt::SteeredClock* time_base,
                         rt::Clock* mono)
    : params_(params), port_(std::move(port)), time_base_(time_base), mono_(mono != nullptr ? mono : &own_mono_),
      lock_(params.dc_lock) {
  const std::string bus = "ethercat bus " + params.name;
  if (!port_) throw std::invalid_argument(bus + ": no port");
  if (params.axes.empty() || params.axes.size() > kMaxAxes) {
    throw std::invalid_argument(bus + ": 1 to " + std::to_string(kMaxAxes) + " axes per bus, got " +
                                std::to_string(params.axes.size()));
  }
  if (params.period_ns < 100 * rt::kNanosPerMicro || params.period_ns > 100 * rt::kNanosPerMilli) {
    throw std::invalid_argument(bus + ": period must be 100 us to 100 ms");
  }
  if (params.sync0_shift_ns < 0 || params.sync0_shift_ns >= params.period_ns) {
    throw std::invalid_argument(bus + ": SYNC0 shift must be in [0, period)");
  }
  if (params.lost_frame_limit == 0 || params.wkc_error_limit == 0) {
    throw std::invalid_argument(bus + ": the lost-frame and working-counter limits must be at least 1");
  }
  axis_count_ = params.axes.size();
  std::set<int> positions;
  std::uint32_t out = 0, in = 0;
  for (std::size_t i = 0; i < axis_count_; ++i) {
    EthercatAxisParams& a = params_.axes[i];
    const std::string w = where(params, a);
    if (!positions.insert(a.position).second) throw std::invalid_argument(w + ": position used twice");
    if (a.rx_objects.empty()) a.rx_objects = default_rx_objects(a.mode);
    if (a.tx_objects.empty()) a.tx_objects = default_tx_objects(a.mode);
    try {
      a.scaling.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(w + ": " + e.what());
    }
    Axis& ax = axes_[i];
    ax.rx = PdoLayout::compile(a.rx_objects, true, w);
    ax.tx = PdoLayout::compile(a.tx_objects, false, w);
    canopen::check_fields_for_mode(ax.rx.field_mask(), ax.tx.field_mask(), a.mode, w);
    ax.scaling = a.scaling;
    out += ax.rx.length();
    in += ax.tx.length();
  }
  if (*positions.rbegin() != static_cast<int>(axis_count_) - 1) {
    throw std::invalid_argument(bus + ": axes must take positions 0.." + std::to_string(axis_count_ - 1) +
                                " on the segment, each once");
  }
  // Image: every slave's outputs, then every slave's inputs, then one mailbox-status byte each.
  out_bytes_ = out;
  image_bytes_ = out + in + static_cast<std::uint32_t>(axis_count_);
  if (image_bytes_ + 8 * kDatagramOverheadBytes + 6 * axis_count_ + 8 > kMaxDatagramData) {
    throw std::invalid_argument(bus + ": the process image (" + std::to_string(image_bytes_) + " bytes) does not fit one frame");
  }
  std::uint32_t o = 0, n = out;
  for (std::size_t i = 0; i < axis_count_; ++i) {
    axes_[i].out_offset = o;
    axes_[i].in_offset = n;
    axes_[i].status_offset = out + in + static_cast<std::uint32_t>(i);
    o += axes_[i].rx.length();
    n += axes_[i].tx.length();
  }
  slaves_.resize(axis_count_);
  transport_ = std::make_unique<Transport>(*port_, *mono_, params_.frame_timeout_ns, params_.frame_retries);
}

EthercatBus::~EthercatBus() = default;

rt::Nanos EthercatBus::mono_of(rt::Nanos master) const noexcept {
  return time_base_ != nullptr ? time_base_->to_mono(master) : master;
}

void EthercatBus::deactivate() noexcept {
  if (!activated_) return;
  activated_ = false;
  in_flight_ = false;
  // Back to PRE-OP: the drives' outputs go to their safe state, the mailbox stays usable.
  try {
    const std::uint16_t preop = static_cast<std::uint16_t>(AlState::kPreOp);
    std::uint8_t b[2];
    put_u16(b, preop);
    transport_->bwr(reg::kAlControl, b, 2);
    const std::uint8_t off = 0;
    transport_->bwr(reg::kDcActivation, &off, 1);
  } catch (const std::exception&) {
    // Nothing answers: the slaves' watchdogs take them to SAFE-OP on their own.
  }
  phase_ = StartupPhase::kPreOp;
}

std::uint64_t EthercatBus::sdo_read(std::size_t axis, std::uint16_t index, std::uint8_t sub) {
  MailboxClient m(*transport_, slaves_.at(axis).station, slaves_[axis].mailbox, params_.sdo_timeout_ns);
  return CoeSdoClient(m).read(index, sub);
}
void EthercatBus::sdo_write(std::size_t axis, std::uint16_t index, std::uint8_t sub, std::uint64_t value, std::size_t bytes) {
  MailboxClient m(*transport_, slaves_.at(axis).station, slaves_[axis].mailbox, params_.sdo_timeout_ns);
  CoeSdoClient(m).write(index, sub, value, bytes);
}
std::vector<std::uint8_t> EthercatBus::sdo_upload(std::size_t axis, std::uint16_t index, std::uint8_t sub) {
  MailboxClient m(*transport_, slaves_.at(axis).station, slaves_[axis].mailbox, params_.sdo_timeout_ns);
  return CoeSdoClient(m).upload(index, sub);
}
void EthercatBus::sdo_download(std::size_t axis, std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& d) {
  MailboxClient m(*transport_, slaves_.at(axis).station, slaves_[axis].mailbox, params_.sdo_timeout_ns);
  CoeSdoClient(m).download(index, sub, d);
}

}  // namespace motion::drivers::ethercat
