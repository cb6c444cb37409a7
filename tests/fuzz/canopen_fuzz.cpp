// libFuzzer target: every CANopen decoder of the master and the node, fed arbitrary frames
// (docs/faults.md row 6). Each input is a stream of 11-byte records: id (2 bytes, little-endian, the
// top bits choosing RTR/error flags), length, 8 data bytes. Invariants: a decoder that accepts
// a frame agrees with its COB-ID and length; a TPDO that unpacks packs back to the same bytes
// (one of another length, an error frame or a remote request is refused, its values untouched); the SDO server answers only on
// its own channel with a full frame and never serves more than its limit; the SDO client ends
// every transfer in a defined state and never holds more than the server could send.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include "drivers/canopen/can_error.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/canopen/pdo_mapping.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "drivers/canopen/sdo_server.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace co = motion::drivers::canopen;

namespace {

constexpr std::uint8_t kNode = 5;

// A small object dictionary: an expedited object, a long (segmented) one, a read-only one.
class Dictionary final : public co::ObjectAccess {
 public:
  Dictionary() {
    objects_[{0x1000, 0}] = {0x92, 0x01, 0x02, 0x00};
    objects_[{0x1008, 0}] = std::vector<std::uint8_t>(100, 'm');
    objects_[{0x6060, 0}] = {0x08};
  }
  std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t>& out) override {
    const auto it = objects_.find({index, sub});
    if (it == objects_.end()) return 0x06020000;  // object does not exist
    out = it->second;
    return 0;
  }
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& in) override {
    if (index == 0x1000) return 0x06010002;  // read only
    check(in.size() <= co::SdoServer::kMaxTransfer);
    auto it = objects_.find({index, sub});
    if (it == objects_.end()) return 0x06020000;
    it->second = in;
    return 0;
  }

 private:
  std::map<std::pair<std::uint16_t, std::uint8_t>, std::vector<std::uint8_t>> objects_;
};

const std::vector<co::PdoMap>& tpdo_maps() {
  static const std::vector<co::PdoMap> maps = {
      co::PdoMap::compile({{0x6041, 0}, {0x6064, 0}}, false, "sw+position"),
      co::PdoMap::compile({{0x606C, 0}, {0x6077, 0}}, false, "velocity+torque"),
      co::PdoMap::compile({{0x6041, 0}, {0x6061, 0}, {0x1013, 0}}, false, "sw+mode+timestamp"),
  };
  return maps;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Dictionary od;
  co::SdoServer server(kNode, od);
  co::SdoClient client(kNode, 1'000'000);
  co::CanFrame request;
  if (size > 0) {
    if ((data[0] & 1u) != 0) {
      client.start_upload(0x1008, 0, 0, request);
    } else {
      client.start_download(0x1008, 0, std::vector<std::uint8_t>(data[0], 0x5A), 0, request);
    }
  }
  motion::rt::Nanos now = 0;
  for (std::size_t at = 1; at + 11 <= size; at += 11) {
    co::CanFrame f;
    const std::uint16_t raw_id = static_cast<std::uint16_t>(data[at] | (data[at + 1] << 8));
    f.id = raw_id & 0x7FFu;
    if ((raw_id & 0x8000u) != 0) f.flags |= co::CanFrame::kError;
    if ((raw_id & 0x4000u) != 0) f.flags |= co::CanFrame::kRtr;
    f.len = data[at + 2];  // may exceed 8: decoders must not trust it
    std::memcpy(f.data.data(), data + at + 3, 8);
    now += 100'000;

    co::Emergency e;
    if (co::decode_emcy(f, e)) check(f.id > 0x80 && f.id <= 0xFF && !f.is_error());
    std::uint8_t node = 0;
    co::NmtState state{};
    if (co::decode_heartbeat(f, node, state)) check(f.id == 0x700u + node && node >= 1 && node <= 127);
    co::NmtCommand command{};
    if (co::decode_nmt(f, command, node)) check(f.id == 0 && !f.is_error());
    co::CanErrorInfo info{};
    if (co::decode_can_error(f, info)) check(f.is_error());

    for (const co::PdoMap& map : tpdo_maps()) {
      co::RawInputs in;
      in.statusword = 0xBEEF;
      const bool ok = map.unpack(f, in);
      check(ok == (f.len == map.length() && !f.is_error() && !f.is_rtr()));
      if (!ok) {
        check(in.statusword == 0xBEEF);  // untouched
        continue;
      }
      co::CanFrame back;
      map.pack(in, back);
      check(back.len == f.len && std::memcmp(back.data.data(), f.data.data(), f.len) == 0);
    }

    co::CanFrame out;
    if (server.on_frame(f, out)) check(out.id == co::cob::kSdoTx + kNode && out.len == 8);
    if (client.on_frame(f, now, out)) check(out.id == co::cob::kSdoRx + kNode && out.len == 8);
    if (client.poll(now, out)) check(out.id == co::cob::kSdoRx + kNode);
    check(client.data().size() <= co::SdoServer::kMaxTransfer + 7);
  }
  const auto s = client.status();
  check(s == co::SdoClient::Status::kBusy || s == co::SdoClient::Status::kDone ||
        s == co::SdoClient::Status::kAborted || s == co::SdoClient::Status::kTimedOut || size == 0);
  return 0;
}
