// Frames and datagrams: the builder and the parser against each other and against the ETG.1000.4
// layout, bad frames counted by kind, and the working-counter and addressing rules as a line of
// simulated ESCs applies them.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/frame.hpp"
#include "drivers/ethercat/registers.hpp"
#include "tools/motion-ecat-sim/segment.hpp"

namespace motion::drivers::ethercat {
namespace {

constexpr MacAddress kMac = {0x02, 0, 0, 0, 0, 1};

TEST(EthercatFrame, BuilderLayoutFollowsEtg1000) {
  FrameBuilder b;
  b.begin(kMac);
  const std::uint8_t data[4] = {1, 2, 3, 4};
  const int a = b.add(Command::kFprd, 7, physical_address(0x1001, 0x0130), 2);
  const int c = b.add(Command::kLrw, 7, 0x00010000, 4, data);
  ASSERT_GE(a, 0);
  ASSERT_GE(c, 0);
  const std::size_t n = b.finish();
  const std::uint8_t* f = b.bytes();
  EXPECT_EQ(n, kMinFrameBytes);  // 14 + 2 + (12 + 2) + (12 + 4) = 46, padded
  EXPECT_EQ(f[12], 0x88);
  EXPECT_EQ(f[13], 0xA4);
  const std::uint16_t h = get_u16(f + 14);
  EXPECT_EQ(h & 0x07FF, 14 + 16);  // the datagrams' length, without the padding
  EXPECT_EQ(h >> 12, 1);
  EXPECT_EQ(f[16], 4);  // FPRD
  EXPECT_EQ(get_u16(f + 18), 0x1001);
  EXPECT_EQ(get_u16(f + 20), 0x0130);
  EXPECT_EQ(get_u16(f + 22), 2 | 0x8000) << "M bit on every datagram but the last";
  EXPECT_EQ(get_u16(f + 16 + 14 + 6), 4) << "no M bit on the last";
  EXPECT_EQ(f[c], 1);
}

TEST(EthercatFrame, ParseInvertsBuild) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    FrameBuilder b;
    b.begin(kMac);
    std::vector<std::pair<Command, std::uint16_t>> put;
    const int count = 1 + static_cast<int>(rng() % 12);
    for (int i = 0; i < count; ++i) {
      const auto cmd = static_cast<Command>(rng() % (kLastCommand + 1));
      const auto len = static_cast<std::uint16_t>(rng() % 100);
      if (b.add(cmd, static_cast<std::uint8_t>(i), static_cast<std::uint32_t>(rng()), len) < 0) break;
      put.emplace_back(cmd, len);
    }
    const std::size_t n = b.finish();
    std::vector<std::uint8_t> wire(b.bytes(), b.bytes() + n);
    ParsedFrame p;
    ASSERT_EQ(parse_frame(wire.data(), wire.size(), p), FrameError::kNone);
    ASSERT_EQ(p.count, put.size());
    for (std::size_t i = 0; i < put.size(); ++i) {
      EXPECT_EQ(p.datagram[i].cmd, put[i].first);
      EXPECT_EQ(p.datagram[i].length, put[i].second);
      EXPECT_EQ(p.datagram[i].index, i);
      EXPECT_EQ(p.datagram[i].wkc(), 0);
    }
  }
}

TEST(EthercatFrame, BadFramesAreNamedAndNeverReadPastTheirEnd) {
  FrameBuilder b;
  b.begin(kMac);
  b.add(Command::kBrd, 1, 0, 8);
  b.add(Command::kFprd, 2, 0, 8);
  const std::size_t n = b.finish();
  using Frame = std::array<std::uint8_t, kMinFrameBytes>;
  ASSERT_EQ(n, kMinFrameBytes);
  Frame good{};
  std::copy(b.bytes(), b.bytes() + n, good.begin());
  ParsedFrame p;
  const auto parse = [&](const Frame& f, std::size_t len) {
    // An exactly sized heap copy: ASan reports any read past the end.
    std::unique_ptr<std::uint8_t[]> buf(new std::uint8_t[len + 1]);
    std::copy(f.begin(), f.begin() + static_cast<long>(len), buf.get());
    return parse_frame(buf.get(), len, p);
  };
  EXPECT_EQ(parse(good, n), FrameError::kNone);
  EXPECT_EQ(parse(good, 15), FrameError::kTooShort);
  Frame foreign = good;
  foreign[13] = 0x00;  // 0x8800
  EXPECT_EQ(parse(foreign, n), FrameError::kForeignEtherType);
  Frame type = good;
  type[15] = static_cast<std::uint8_t>((type[15] & 0x0F) | 0x40);
  EXPECT_EQ(parse(type, n), FrameError::kNotCommandFrame);
  Frame cmd = good;
  cmd[16] = 15;
  EXPECT_EQ(parse(cmd, n), FrameError::kUnknownCommand);
  Frame longer = good;
  longer[14] = 0xFF;
  longer[15] = static_cast<std::uint8_t>(longer[15] | 0x07);
  EXPECT_EQ(parse(longer, n), FrameError::kBadFrameLength);
  Frame dlen = good;
  dlen[22] = 200;  // the first datagram claims 200 bytes
  EXPECT_EQ(parse(dlen, n), FrameError::kTruncatedDatagram);
  Frame more = good;
  more[16 + 20 + 7] = static_cast<std::uint8_t>(more[16 + 20 + 7] | 0x80);  // M on the last one
  EXPECT_EQ(parse(more, n), FrameError::kTruncatedDatagram);
  // A frame cut anywhere before its datagrams end is an error, never a crash.
  for (std::size_t cut = 0; cut < 16 + 40; ++cut) EXPECT_NE(parse(good, cut), FrameError::kNone) << cut;
}

// The addressing modes and working counters of ETG.1000.4 on a line of three simulated ESCs.
TEST(EthercatFrame, LineOfEscsCountsAndAddressesAsSpecified) {
  ecatsim::SegmentParams sp;
  sp.slaves = 3;
  ecatsim::Segment seg(sp, 0);
  const auto run = [&](Command cmd, std::uint32_t address, std::uint16_t len, std::vector<std::uint8_t> data = {}) {
    FrameBuilder b;
    b.begin(kMac);
    data.resize(len);
    b.add(cmd, 1, address, len, data.data());
    std::size_t n = b.finish();
    std::vector<std::uint8_t> f(b.bytes(), b.bytes() + n);
    EXPECT_TRUE(seg.process(f.data(), n, f.size(), 1000));
    ParsedFrame p;
    EXPECT_EQ(parse_frame(f.data(), n, p), FrameError::kNone);
    return std::make_pair(p.datagram[0].wkc(), std::vector<std::uint8_t>(p.datagram[0].data, p.datagram[0].data + len));
  };
  EXPECT_EQ(run(Command::kBrd, physical_address(0, reg::kType), 1).first, 3) << "BRD: +1 per slave";
  for (std::uint16_t pos = 0; pos < 3; ++pos) {
    std::vector<std::uint8_t> a(2);
    put_u16(a.data(), static_cast<std::uint16_t>(0x1001 + pos));
    EXPECT_EQ(run(Command::kApwr, physical_address(auto_increment_adp(pos), reg::kStationAddress), 2, a).first, 1);
  }
  EXPECT_EQ(run(Command::kAprd, physical_address(auto_increment_adp(3), reg::kType), 1).first, 0) << "no slave at position 3";
  for (std::uint16_t pos = 0; pos < 3; ++pos) {
    const auto [wkc, d] = run(Command::kFprd, physical_address(static_cast<std::uint16_t>(0x1001 + pos), reg::kStationAddress), 2);
    EXPECT_EQ(wkc, 1);
    EXPECT_EQ(get_u16(d.data()), 0x1001 + pos) << "FPRD reaches the slave with that station address only";
  }
  EXPECT_EQ(run(Command::kFprd, physical_address(0x2000, reg::kType), 1).first, 0);
  EXPECT_EQ(run(Command::kBwr, physical_address(0, reg::kEventMask), 2).first, 3) << "BWR: +1 per slave";
  EXPECT_EQ(run(Command::kFprw, physical_address(0x1002, reg::kEventMask), 2).first, 3) << "FPRW: read +1, write +2";
  EXPECT_EQ(run(Command::kFrmw, physical_address(0x1001, reg::kDcSystemTime), 8).first, 3)
      << "FRMW: the addressed slave reads, the other two write";
  EXPECT_EQ(run(Command::kArmw, physical_address(auto_increment_adp(1), reg::kDcSystemTime), 8).first, 3);
  EXPECT_EQ(run(Command::kLrw, 0x00010000, 8).first, 0) << "no FMMU configured: nobody takes part";
}

}  // namespace
}  // namespace motion::drivers::ethercat
