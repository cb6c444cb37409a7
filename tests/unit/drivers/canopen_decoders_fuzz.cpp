// libFuzzer target for everything that decodes a frame from the wire (FAULTS row 6): the
// message decoders, PDO unpacking, and the SDO client and server state machines. Built with
// -DMOTION_BUILD_FUZZERS=ON and clang; run: build/bin/canopen_decoders_fuzz -max_total_time=60
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "drivers/canopen/can_error.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/canopen/pdo_mapping.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "drivers/canopen/sdo_server.hpp"

namespace {

using namespace motion::drivers::canopen;

class Dictionary final : public ObjectAccess {
 public:
  std::uint32_t read(std::uint16_t i, std::uint8_t, std::vector<std::uint8_t>& out) override {
    if (i == 0x1000) return sdo_abort::kNoObject;
    out.assign(static_cast<std::size_t>(i % 40), 0x5A);
    return 0;
  }
  std::uint32_t write(std::uint16_t, std::uint8_t, const std::vector<std::uint8_t>& in) override {
    return in.size() > 100 ? sdo_abort::kLengthTooHigh : 0;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const PdoMap rx = PdoMap::compile({{0x6040, 0}, {0x6060, 0}, {0x607A, 0}}, true, "fuzz");
  static const PdoMap tx = PdoMap::compile({{0x6041, 0}, {0x6064, 0}, {0x6077, 0}}, false, "fuzz");
  static Dictionary od;
  static SdoServer server(5, od);
  static SdoClient client(5, 1000);
  // Each 11 input bytes are one frame: id (2), DLC and flags (1), data (8).
  for (std::size_t off = 0; off + 11 <= size; off += 11) {
    CanFrame f;
    f.id = static_cast<std::uint32_t>(data[off] | (data[off + 1] << 8)) & 0x7FF;
    f.len = static_cast<std::uint8_t>(data[off + 2] & 0x0F);
    if (f.len > 8) f.len = 8;
    f.flags = static_cast<std::uint8_t>(data[off + 2] >> 4);
    for (std::size_t i = 0; i < 8; ++i) f.data[i] = data[off + 3 + i];
    Emergency e;
    std::uint8_t node = 0;
    NmtState s{};
    NmtCommand c{};
    CanErrorInfo info;
    RawInputs in;
    RawOutputs out;
    decode_emcy(f, e);
    decode_heartbeat(f, node, s);
    decode_nmt(f, c, node);
    decode_can_error(f, info);
    tx.unpack(f, in);
    rx.unpack(f, out);
    CanFrame answer;
    f.id = 0x605;
    server.on_frame(f, answer);
    if (client.status() != SdoClient::Status::kBusy) client.start_upload(0x2000, 1, 0, answer);
    f.id = 0x585;
    client.on_frame(f, 0, answer);
  }
  return 0;
}
