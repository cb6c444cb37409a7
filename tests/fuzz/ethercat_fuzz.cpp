// libFuzzer target: the EtherCAT decoders of the master and of the simulated slaves, fed arbitrary
// bytes as a received frame. Invariants: parse_frame never reads past the frame (ASan) and every
// datagram it returns lies inside it; a frame it accepts re-parses identically after a line of
// simulated ESCs has processed it in place (they change data, ADP and WKC, never the layout); the
// mailbox and CoE decoders accept only messages whose declared length fits; the SII parser
// returns without reading past its image.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "drivers/ethercat/coe.hpp"
#include "drivers/ethercat/frame.hpp"
#include "drivers/ethercat/mailbox.hpp"
#include "drivers/ethercat/sii.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tools/motion-ecat-sim/coe_server.hpp"
#include "tools/motion-ecat-sim/segment.hpp"

namespace ec = motion::drivers::ethercat;

namespace {

class EmptyDictionary final : public motion::drivers::canopen::ObjectAccess {
 public:
  std::uint32_t read(std::uint16_t, std::uint8_t, std::vector<std::uint8_t>& out) override {
    out.assign(40, 'x');  // longer than one expedited transfer
    return 0;
  }
  std::uint32_t write(std::uint16_t, std::uint8_t, const std::vector<std::uint8_t>&) override { return 0; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > ec::kMaxFrameBytes) return 0;
  std::vector<std::uint8_t> frame(data, data + size);  // exactly sized: ASan sees any overread
  ec::ParsedFrame p;
  const ec::FrameError e = ec::parse_frame(frame.data(), frame.size(), p);
  check(p.count <= ec::ParsedFrame::kMaxDatagrams);
  for (std::size_t i = 0; i < p.count; ++i) {
    const ec::DatagramView& d = p.datagram[i];
    check(d.data >= frame.data() && d.data + d.length + ec::kWkcBytes <= frame.data() + frame.size());
  }
  if (e == ec::FrameError::kNone) {
    static motion::ecatsim::Segment* segment = [] {
      motion::ecatsim::SegmentParams sp;
      sp.slaves = 3;
      return new motion::ecatsim::Segment(sp, 0);
    }();
    std::vector<std::uint8_t> copy = frame;
    std::size_t len = copy.size();
    segment->process(copy.data(), len, copy.size(), 1000);
    ec::ParsedFrame q;
    check(ec::parse_frame(copy.data(), len, q) == ec::FrameError::kNone);
    check(q.count == p.count);
    for (std::size_t i = 0; i < q.count; ++i) check(q.datagram[i].length == p.datagram[i].length && q.datagram[i].cmd == p.datagram[i].cmd);
  }
  // The same bytes as a mailbox message, and as an SII image.
  ec::MailboxHeader h;
  if (ec::decode_mailbox_header(data, size, h)) check(ec::kMailboxHeaderBytes + h.length <= size);
  ec::CoeEmergency em;
  if (ec::decode_coe_emergency(data, size, em)) check(size >= ec::kMailboxHeaderBytes + ec::kCoeHeaderBytes + 8);
  EmptyDictionary od;
  motion::ecatsim::CoeServer server(od, 128);
  const std::vector<std::uint8_t> reply = server.on_message(data, size);
  check(reply.size() <= 128);
  std::vector<std::uint16_t> words(size / 2);
  for (std::size_t i = 0; i < words.size(); ++i) words[i] = static_cast<std::uint16_t>(data[2 * i] | (data[2 * i + 1] << 8));
  if (words.size() >= ec::sii::kFirstCategory) (void)ec::parse_sii(words);
  check(ec::sii_category_end(words) <= words.size());
  return 0;
}
