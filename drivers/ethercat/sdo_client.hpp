#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/ethercat/mailbox_client.hpp"

namespace motion::drivers::ethercat {

/// An SDO transfer the slave aborted (or that broke the protocol): the code and its name.
class CoeSdoError : public std::runtime_error {
 public:
  CoeSdoError(const std::string& what, std::uint32_t code) : std::runtime_error(what), code_(code) {}
  std::uint32_t abort_code() const noexcept { return code_; }

 private:
  std::uint32_t code_;
};

/// CoE SDO client (ETG.1000.6 §5.6.2): upload and download, expedited (≤ 4 bytes) and normal
/// with segments when an object does not fit one mailbox message. Non-RT.
class CoeSdoClient {
 public:
  explicit CoeSdoClient(MailboxClient& mailbox) noexcept : mbx_(mailbox) {}

  /// Writes `data` to index:sub. Throws CoeSdoError (abort code named) or TransportError.
  void download(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& data);
  /// Reads index:sub.
  std::vector<std::uint8_t> upload(std::uint16_t index, std::uint8_t sub);

  /// Little-endian integer helpers of `bytes` bytes.
  void write(std::uint16_t index, std::uint8_t sub, std::uint64_t value, std::size_t bytes);
  std::uint64_t read(std::uint16_t index, std::uint8_t sub);

  /// Segments exchanged so far (counts both directions), for tests.
  std::uint64_t segments() const noexcept { return segments_; }

 private:
  std::vector<std::uint8_t> exchange(const std::vector<std::uint8_t>& request, std::uint16_t index, std::uint8_t sub);
  std::string where(std::uint16_t index, std::uint8_t sub) const;
  MailboxClient& mbx_;
  std::uint64_t segments_ = 0;
};

}  // namespace motion::drivers::ethercat
