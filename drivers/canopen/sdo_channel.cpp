#include "drivers/canopen/sdo_channel.hpp"

#include <cstdio>

#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "rt/clock.hpp"

namespace motion::drivers::canopen {
namespace {

std::string object_name(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "node %u object %04Xh sub %u", node, index, sub);
  return buf;
}

void run(CanPort& port, SdoClient& c, const CanFrame& first, const std::function<void(const CanFrame&)>& other,
         const std::string& what) {
  if (!port.send(first)) throw SdoError("SDO " + what + ": cannot send the request", sdo_abort::kGeneral);
  CanFrame in, out;
  while (c.status() == SdoClient::Status::kBusy) {
    port.wait_readable(rt::kNanosPerMilli);
    const rt::Nanos now = rt::monotonic_now();
    while (c.status() == SdoClient::Status::kBusy && port.receive(in)) {
      if (c.on_frame(in, now, out)) {
        port.send(out);
      } else if (in.id != c.response_cob_id() && other) {
        other(in);
      }
    }
    if (c.poll(rt::monotonic_now(), out)) port.send(out);
  }
  if (c.status() != SdoClient::Status::kDone) {
    char code[16];
    std::snprintf(code, sizeof(code), "%08X", c.abort_code());
    throw SdoError("SDO " + what + " " + sdo_status_name(c.status()) + ": abort 0x" + code + " (" +
                       sdo_abort_text(c.abort_code()) + ")",
                   c.abort_code());
  }
}

}  // namespace

std::vector<std::uint8_t> SdoChannel::upload(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  SdoClient c(node, timeout_ns_);
  CanFrame f;
  c.start_upload(index, sub, rt::monotonic_now(), f);
  run(port_, c, f, other, "read of " + object_name(node, index, sub));
  return c.data();
}

void SdoChannel::download(std::uint8_t node, std::uint16_t index, std::uint8_t sub,
                          const std::vector<std::uint8_t>& data) {
  SdoClient c(node, timeout_ns_);
  CanFrame f;
  c.start_download(index, sub, data, rt::monotonic_now(), f);
  run(port_, c, f, other, "write of " + object_name(node, index, sub));
}

void SdoChannel::write(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes) {
  std::vector<std::uint8_t> d(static_cast<std::size_t>(bytes));
  write_le(d.data(), value, bytes);
  download(node, index, sub, d);
}

std::uint32_t SdoChannel::read_u32(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
  const auto d = upload(node, index, sub);
  std::uint8_t b[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < d.size() && i < 4; ++i) b[i] = d[i];
  return read_le(b, 4);
}

}  // namespace motion::drivers::canopen
