#pragma once

#include <cstdint>
#include <vector>

#include "drivers/canopen/can_frame.hpp"

namespace motion::drivers::canopen {

/// The client side of one SDO channel (CiA 301): expedited and segmented upload and download,
/// toggle checking, abort codes in both directions, and a response timeout.
/// A pure state machine: it is fed the server's frames and the time, and hands back frames to
/// send. It runs outside the cycle (it allocates for segmented data). Not RT-safe.
class SdoClient {
 public:
  enum class Status : std::uint8_t {
    kIdle,      ///< no transfer started
    kBusy,      ///< waiting for the server
    kDone,      ///< finished; data() holds an upload's bytes
    kAborted,   ///< ended by an abort (ours or the server's); abort_code() says why
    kTimedOut,  ///< the server did not answer in time; an abort 0x05040000 was sent
  };

  SdoClient(std::uint8_t node_id, rt::Nanos timeout_ns) noexcept
      : node_(node_id), timeout_ns_(timeout_ns) {}

  /// Starts reading index:sub. `out` is the request to send.
  void start_upload(std::uint16_t index, std::uint8_t sub, rt::Nanos now, CanFrame& out);
  /// Starts writing `bytes` to index:sub (expedited for ≤ 4 bytes, else segmented).
  void start_download(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& bytes,
                      rt::Nanos now, CanFrame& out);

  /// Feeds a received frame. Returns true when `out` holds a frame to send. Frames that are not
  /// this channel's server responses are ignored.
  bool on_frame(const CanFrame& in, rt::Nanos now, CanFrame& out);
  /// Checks the timeout; returns true when `out` holds the abort to send.
  bool poll(rt::Nanos now, CanFrame& out);

  Status status() const noexcept { return status_; }
  std::uint32_t abort_code() const noexcept { return abort_; }
  const std::vector<std::uint8_t>& data() const noexcept { return data_; }
  std::uint8_t node_id() const noexcept { return node_; }
  std::uint32_t request_cob_id() const noexcept { return cob::kSdoRx + node_; }
  std::uint32_t response_cob_id() const noexcept { return cob::kSdoTx + node_; }

 private:
  enum class Phase : std::uint8_t { kNone, kInitUpload, kUploadSegment, kInitDownload, kDownloadSegment };

  CanFrame frame() const noexcept;
  void make_abort(std::uint32_t code, CanFrame& out);
  void next_download_segment(CanFrame& out);

  std::uint8_t node_;
  rt::Nanos timeout_ns_;
  Status status_ = Status::kIdle;
  Phase phase_ = Phase::kNone;
  std::uint16_t index_ = 0;
  std::uint8_t sub_ = 0;
  std::uint32_t abort_ = 0;
  bool toggle_ = false;
  bool size_known_ = false;
  std::uint32_t size_ = 0;
  std::size_t offset_ = 0;
  std::vector<std::uint8_t> data_;
  rt::Nanos deadline_ = 0;
};

const char* sdo_status_name(SdoClient::Status status) noexcept;

}  // namespace motion::drivers::canopen
