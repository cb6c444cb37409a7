#include "tools/motion-ecat-sim/segment.hpp"

#include <cstdio>
#include <stdexcept>

namespace motion::ecatsim {

using namespace drivers::ethercat;

Segment::Segment(const SegmentParams& p, rt::Nanos now) : p_(p), sync0_log_(p.slaves) {
  if (p.slaves == 0 || p.slaves > 64) throw std::invalid_argument("a segment has 1 to 64 slaves");
  for (std::size_t i = 0; i < p.slaves; ++i) {
    SlaveIdentity id = p.identity;
    id.serial = static_cast<std::uint32_t>(i + 1);
    for (const auto& [pos, o] : p.identity_overrides) {
      if (pos == i) id = o;
    }
    const double drift = i < p.drift_ppm.size() ? p.drift_ppm[i] : 0.0;
    slaves_.push_back(std::make_unique<SimSlave>(id, p.plant, drift, now));
    sync0_log_[i].reserve(1 << 16);
  }
}

void Segment::tick(rt::Nanos now) {
  for (std::size_t i = 0; i < slaves_.size(); ++i) {
    slaves_[i]->run_sync0_until(now, log_ ? &sync0_log_[i] : nullptr);
    slaves_[i]->tick(now);
  }
}

bool Segment::process(std::uint8_t* frame, std::size_t& len, std::size_t /*cap*/, rt::Nanos arrival_ns) noexcept {
  ParsedFrame f;
  if (parse_frame(frame, len, f) != FrameError::kNone) {
    ++malformed_;  // an ESC forwards what it cannot parse; the master's parser drops it
    return true;
  }
  ++frames_;
  bool cyclic = false;
  for (std::size_t j = 0; j < f.count; ++j) cyclic = cyclic || f.datagram[j].cmd == Command::kLrw;
  if (cyclic) ++cyclic_;
  const SegmentFaults& x = p_.faults;
  const auto in = [&](std::uint64_t from, std::uint64_t count) { return cyclic && from != 0 && cyclic_ >= from && cyclic_ < from + count; };
  if (in(x.drop_from, x.drop_count)) {
    ++dropped_;
    return false;
  }
  const std::size_t n = slaves_.size();
  if (cyclic && cyclic_ == x.safe_op_at && x.safe_op_slave < n) slaves_[x.safe_op_slave]->force_state(AlState::kSafeOp, x.safe_op_code);
  if (cyclic && cyclic_ == x.drive_fault_at && x.drive_fault_slave < n) slaves_[x.drive_fault_slave]->drive_fault(x.drive_fault_code);
  slaves_[0]->ignore_logical = in(x.wrong_wkc_from, x.wrong_wkc_count);
  const rt::Nanos last = arrival_ns + static_cast<rt::Nanos>(n) * p_.hop_delay_ns;
  for (std::size_t i = 0; i < n; ++i) {
    const rt::Nanos t = arrival_ns + static_cast<rt::Nanos>(i + 1) * p_.hop_delay_ns;
    // SYNC0s that fell before this frame reached the slave act first, on the outputs they had.
    slaves_[i]->run_sync0_until(t, log_ ? &sync0_log_[i] : nullptr);
    const rt::Nanos back = i + 1 < n ? 2 * last - t : 0;
    for (std::size_t j = 0; j < f.count; ++j) slaves_[i]->process(f.datagram[j], t, back);
  }
  slaves_[0]->ignore_logical = false;
  for (auto& s : slaves_) s->after_frame(arrival_ns);
  // The first slave sets the locally-administered bit of the source address on the way back, so the
  // master (and a capture) can tell the returned frame from the one it sent.
  frame[6] = static_cast<std::uint8_t>(frame[6] | 0x02);
  return true;
}

void Segment::write_sync0_log(const std::string& path) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + path);
  for (std::size_t i = 0; i < sync0_log_.size(); ++i) {
    for (std::size_t k = 0; k < sync0_log_[i].size(); ++k) {
      std::fprintf(f, "%zu %zu %lld\n", i, k, static_cast<long long>(sync0_log_[i][k]));
    }
  }
  std::fclose(f);
}

}  // namespace motion::ecatsim
