#include "drivers/canopen/sdo_client.hpp"

#include <algorithm>

#include "drivers/canopen/sdo_abort.hpp"

namespace motion::drivers::canopen {
namespace {

// Command specifiers of CiA 301 (top three bits of byte 0).
constexpr std::uint8_t kCcsDownloadSegment = 0;
constexpr std::uint8_t kCcsInitDownload = 1;
constexpr std::uint8_t kCcsInitUpload = 2;
constexpr std::uint8_t kCcsUploadSegment = 3;
constexpr std::uint8_t kCsAbort = 4;
constexpr std::uint8_t kScsUploadSegment = 0;
constexpr std::uint8_t kScsDownloadSegment = 1;
constexpr std::uint8_t kScsInitUpload = 2;
constexpr std::uint8_t kScsInitDownload = 3;

std::uint8_t u8(unsigned v) { return static_cast<std::uint8_t>(v); }

}  // namespace

CanFrame SdoClient::frame() const noexcept {
  CanFrame f;
  f.id = request_cob_id();
  f.len = 8;  // SDO frames are always 8 bytes
  return f;
}

void SdoClient::make_abort(std::uint32_t code, CanFrame& out) {
  out = frame();
  out.data[0] = u8(kCsAbort << 5);
  write_le(&out.data[1], index_, 2);
  out.data[3] = sub_;
  write_le(&out.data[4], code, 4);
  abort_ = code;
  status_ = Status::kAborted;
  phase_ = Phase::kNone;
}

void SdoClient::start_upload(std::uint16_t index, std::uint8_t sub, rt::Nanos now, CanFrame& out) {
  index_ = index;
  sub_ = sub;
  abort_ = 0;
  data_.clear();
  toggle_ = false;
  status_ = Status::kBusy;
  phase_ = Phase::kInitUpload;
  deadline_ = now + timeout_ns_;
  out = frame();
  out.data[0] = u8(kCcsInitUpload << 5);
  write_le(&out.data[1], index, 2);
  out.data[3] = sub;
}

void SdoClient::start_download(std::uint16_t index, std::uint8_t sub,
                               const std::vector<std::uint8_t>& bytes, rt::Nanos now, CanFrame& out) {
  index_ = index;
  sub_ = sub;
  abort_ = 0;
  data_ = bytes;
  offset_ = 0;
  toggle_ = false;
  status_ = Status::kBusy;
  phase_ = Phase::kInitDownload;
  deadline_ = now + timeout_ns_;
  out = frame();
  write_le(&out.data[1], index, 2);
  out.data[3] = sub;
  if (!bytes.empty() && bytes.size() <= 4) {
    const unsigned n = 4 - static_cast<unsigned>(bytes.size());  // bytes that carry no data
    out.data[0] = u8((kCcsInitDownload << 5) | (n << 2) | 0x03);  // e = 1, s = 1
    std::copy(bytes.begin(), bytes.end(), out.data.begin() + 4);
    offset_ = bytes.size();
  } else {
    out.data[0] = u8((kCcsInitDownload << 5) | 0x01);  // segmented, size indicated
    write_le(&out.data[4], static_cast<std::uint32_t>(bytes.size()), 4);
  }
}

void SdoClient::next_download_segment(CanFrame& out) {
  const std::size_t left = data_.size() - offset_;
  const std::size_t n = std::min<std::size_t>(7, left);
  const bool last = n == left;
  out = frame();
  out.data[0] = u8((kCcsDownloadSegment << 5) | (toggle_ ? 0x10u : 0u) |
                   (static_cast<unsigned>(7 - n) << 1) | (last ? 1u : 0u));
  std::copy_n(data_.begin() + static_cast<std::ptrdiff_t>(offset_), n, out.data.begin() + 1);
  offset_ += n;
  phase_ = Phase::kDownloadSegment;
}

bool SdoClient::on_frame(const CanFrame& in, rt::Nanos now, CanFrame& out) {
  if (status_ != Status::kBusy || in.is_error() || in.is_echo() || in.id != response_cob_id()) {
    return false;
  }
  if (in.len != 8) {
    make_abort(sdo_abort::kBadCommand, out);  // a response is always 8 bytes
    return true;
  }
  const std::uint8_t cmd = in.data[0];
  const unsigned scs = cmd >> 5;
  if (scs == kCsAbort) {
    abort_ = read_le(&in.data[4], 4);
    status_ = Status::kAborted;
    phase_ = Phase::kNone;
    return false;
  }
  deadline_ = now + timeout_ns_;
  const auto same_object = [&] {
    return read_le(&in.data[1], 2) == index_ && in.data[3] == sub_;
  };
  switch (phase_) {
    case Phase::kInitUpload: {
      if (scs != kScsInitUpload) break;
      if (!same_object()) {
        make_abort(sdo_abort::kGeneral, out);
        return true;
      }
      const bool expedited = (cmd & 0x02) != 0;
      const bool size_indicated = (cmd & 0x01) != 0;
      if (expedited) {
        const std::size_t n = size_indicated ? 4 - ((cmd >> 2) & 0x03) : 4;
        data_.assign(in.data.begin() + 4, in.data.begin() + 4 + static_cast<std::ptrdiff_t>(n));
        status_ = Status::kDone;
        phase_ = Phase::kNone;
        return false;
      }
      size_known_ = size_indicated;
      size_ = size_indicated ? read_le(&in.data[4], 4) : 0;
      toggle_ = false;
      out = frame();
      out.data[0] = u8(kCcsUploadSegment << 5);
      phase_ = Phase::kUploadSegment;
      return true;
    }
    case Phase::kUploadSegment: {
      if (scs != kScsUploadSegment) break;
      if (((cmd & 0x10) != 0) != toggle_) {
        make_abort(sdo_abort::kToggleBit, out);
        return true;
      }
      const std::size_t n = 7 - ((cmd >> 1) & 0x07);
      data_.insert(data_.end(), in.data.begin() + 1, in.data.begin() + 1 + static_cast<std::ptrdiff_t>(n));
      if (size_known_ && data_.size() > size_) {
        make_abort(sdo_abort::kLengthTooHigh, out);
        return true;
      }
      if ((cmd & 0x01) != 0) {
        if (size_known_ && data_.size() != size_) {
          make_abort(sdo_abort::kLengthTooLow, out);
          return true;
        }
        status_ = Status::kDone;
        phase_ = Phase::kNone;
        return false;
      }
      toggle_ = !toggle_;
      out = frame();
      out.data[0] = u8((kCcsUploadSegment << 5) | (toggle_ ? 0x10u : 0u));
      return true;
    }
    case Phase::kInitDownload: {
      if (scs != kScsInitDownload) break;
      if (!same_object()) {
        make_abort(sdo_abort::kGeneral, out);
        return true;
      }
      if (offset_ == data_.size() && !data_.empty()) {  // expedited: finished
        status_ = Status::kDone;
        phase_ = Phase::kNone;
        return false;
      }
      toggle_ = false;
      next_download_segment(out);
      return true;
    }
    case Phase::kDownloadSegment: {
      if (scs != kScsDownloadSegment) break;
      if (((cmd & 0x10) != 0) != toggle_) {
        make_abort(sdo_abort::kToggleBit, out);
        return true;
      }
      if (offset_ == data_.size()) {
        status_ = Status::kDone;
        phase_ = Phase::kNone;
        return false;
      }
      toggle_ = !toggle_;
      next_download_segment(out);
      return true;
    }
    case Phase::kNone: return false;
  }
  make_abort(sdo_abort::kBadCommand, out);
  return true;
}

bool SdoClient::poll(rt::Nanos now, CanFrame& out) {
  if (status_ != Status::kBusy || now < deadline_) return false;
  make_abort(sdo_abort::kTimeout, out);
  status_ = Status::kTimedOut;
  return true;
}

const char* sdo_status_name(SdoClient::Status status) noexcept {
  switch (status) {
    case SdoClient::Status::kIdle: return "idle";
    case SdoClient::Status::kBusy: return "busy";
    case SdoClient::Status::kDone: return "done";
    case SdoClient::Status::kAborted: return "aborted";
    case SdoClient::Status::kTimedOut: return "timed out";
  }
  return "unknown";
}

}  // namespace motion::drivers::canopen
