#include "drivers/canopen/sdo_server.hpp"

#include <algorithm>

#include "drivers/canopen/sdo_abort.hpp"

namespace motion::drivers::canopen {
namespace {
std::uint8_t u8(unsigned v) { return static_cast<std::uint8_t>(v); }
}  // namespace

CanFrame SdoServer::frame() const noexcept {
  CanFrame f;
  f.id = cob::kSdoTx + node_;
  f.len = 8;
  return f;
}

void SdoServer::abort(std::uint32_t code, CanFrame& out) {
  out = frame();
  out.data[0] = 0x80;
  write_le(&out.data[1], index_, 2);
  out.data[3] = sub_;
  write_le(&out.data[4], code, 4);
  phase_ = Phase::kNone;
}

bool SdoServer::on_frame(const CanFrame& in, CanFrame& out) {
  if (in.is_error() || in.is_echo() || in.id != cob::kSdoRx + node_) return false;
  if (in.len != 8) {
    abort(sdo_abort::kBadCommand, out);
    return true;
  }
  const std::uint8_t cmd = in.data[0];
  const unsigned ccs = cmd >> 5;
  if (ccs == 4) {  // the client aborted: forget the transfer, no answer
    phase_ = Phase::kNone;
    return false;
  }
  if (ccs == 1 || ccs == 2) {  // a new initiate always replaces a transfer in progress
    index_ = static_cast<std::uint16_t>(read_le(&in.data[1], 2));
    sub_ = in.data[3];
    phase_ = Phase::kNone;
  }
  switch (ccs) {
    case 2: {  // initiate upload
      data_.clear();
      if (const std::uint32_t code = od_.read(index_, sub_, data_); code != 0) {
        abort(code, out);
        return true;
      }
      out = frame();
      write_le(&out.data[1], index_, 2);
      out.data[3] = sub_;
      if (!data_.empty() && data_.size() <= 4) {
        out.data[0] = u8((2u << 5) | ((4u - static_cast<unsigned>(data_.size())) << 2) | 0x03u);
        std::copy(data_.begin(), data_.end(), out.data.begin() + 4);
        return true;
      }
      out.data[0] = u8((2u << 5) | 0x01u);
      write_le(&out.data[4], static_cast<std::uint32_t>(data_.size()), 4);
      phase_ = Phase::kUpload;
      offset_ = 0;
      toggle_ = false;
      return true;
    }
    case 3: {  // upload segment
      if (phase_ != Phase::kUpload) {
        abort(sdo_abort::kBadCommand, out);
        return true;
      }
      if (((cmd & 0x10) != 0) != toggle_) {
        abort(sdo_abort::kToggleBit, out);
        return true;
      }
      const std::size_t n = std::min<std::size_t>(7, data_.size() - offset_);
      const bool last = offset_ + n == data_.size();
      out = frame();
      out.data[0] = u8((toggle_ ? 0x10u : 0u) | (static_cast<unsigned>(7 - n) << 1) | (last ? 1u : 0u));
      std::copy_n(data_.begin() + static_cast<std::ptrdiff_t>(offset_), n, out.data.begin() + 1);
      offset_ += n;
      toggle_ = !toggle_;
      if (last) phase_ = Phase::kNone;
      return true;
    }
    case 1: {  // initiate download
      const bool expedited = (cmd & 0x02) != 0;
      const bool size_indicated = (cmd & 0x01) != 0;
      if (expedited) {
        const std::size_t n = size_indicated ? 4 - ((cmd >> 2) & 0x03) : 4;
        const std::vector<std::uint8_t> bytes(in.data.begin() + 4,
                                              in.data.begin() + 4 + static_cast<std::ptrdiff_t>(n));
        if (const std::uint32_t code = od_.write(index_, sub_, bytes); code != 0) {
          abort(code, out);
          return true;
        }
      } else {
        size_known_ = size_indicated;
        size_ = size_indicated ? read_le(&in.data[4], 4) : 0;
        if (size_known_ && size_ > kMaxTransfer) {
          abort(sdo_abort::kOutOfMemory, out);
          return true;
        }
        data_.clear();
        toggle_ = false;
        phase_ = Phase::kDownload;
      }
      out = frame();
      out.data[0] = u8(3u << 5);
      write_le(&out.data[1], index_, 2);
      out.data[3] = sub_;
      return true;
    }
    case 0: {  // download segment
      if (phase_ != Phase::kDownload) {
        abort(sdo_abort::kBadCommand, out);
        return true;
      }
      if (((cmd & 0x10) != 0) != toggle_) {
        abort(sdo_abort::kToggleBit, out);
        return true;
      }
      const std::size_t n = 7 - ((cmd >> 1) & 0x07);
      data_.insert(data_.end(), in.data.begin() + 1, in.data.begin() + 1 + static_cast<std::ptrdiff_t>(n));
      if (data_.size() > kMaxTransfer || (size_known_ && data_.size() > size_)) {
        abort(sdo_abort::kLengthTooHigh, out);
        return true;
      }
      out = frame();
      out.data[0] = u8((1u << 5) | (toggle_ ? 0x10u : 0u));
      toggle_ = !toggle_;
      if ((cmd & 0x01) != 0) {
        if (size_known_ && data_.size() != size_) {
          abort(sdo_abort::kLengthTooLow, out);
          return true;
        }
        phase_ = Phase::kNone;
        if (const std::uint32_t code = od_.write(index_, sub_, data_); code != 0) {
          abort(code, out);
          return true;
        }
      }
      return true;
    }
    default:
      abort(sdo_abort::kBadCommand, out);
      return true;
  }
}

}  // namespace motion::drivers::canopen
