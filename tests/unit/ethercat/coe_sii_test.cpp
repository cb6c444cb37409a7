// SII layout, mailbox and CoE: the parser against the simulator's builder and a second CRC, and SDO
// transfers (expedited, normal, segmented, aborted) between the master's client and the simulated
// slave's server through real mailbox frames.
#include <gtest/gtest.h>

#include <string>

#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/ethercat/coe_abort.hpp"
#include "drivers/ethercat/mailbox.hpp"
#include "drivers/ethercat/sdo_client.hpp"
#include "drivers/ethercat/sii.hpp"
#include "tests/unit/ethercat/ethercat_rig.hpp"
#include "tools/motion-ecat-sim/sii_image.hpp"

namespace motion::drivers::ethercat {
namespace {

// CRC-8, polynomial x⁸ + x² + x + 1, from its definition: the message with the preset folded into
// its first byte, times x⁸, divided by the polynomial bit by bit; the remainder is the CRC.
std::uint8_t crc8_by_division(const std::uint8_t* p, std::size_t n) {
  std::vector<int> bits;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned byte = i == 0 ? (p[0] ^ 0xFFu) : p[i];
    for (int b = 7; b >= 0; --b) bits.push_back(static_cast<int>((byte >> b) & 1u));
  }
  for (int k = 0; k < 8; ++k) bits.push_back(0);
  unsigned r = 0;
  for (const int bit : bits) {
    r = (r << 1) | static_cast<unsigned>(bit);
    if ((r & 0x100u) != 0) r ^= 0x107u;
  }
  return static_cast<std::uint8_t>(r);
}

TEST(EthercatSii, CrcMatchesPolynomialDivision) {
  std::uint8_t data[14];
  for (int seed = 0; seed < 50; ++seed) {
    for (int i = 0; i < 14; ++i) data[i] = static_cast<std::uint8_t>(seed * 31 + i * 7);
    EXPECT_EQ(sii_crc8(data, 14), crc8_by_division(data, 14)) << seed;
  }
}

TEST(EthercatSii, ParserReadsWhatTheSimulatorWrote) {
  ecatsim::SlaveIdentity id{0x12345678, 0x9ABCDEF0, 0x00020003, 42};
  const auto words = ecatsim::build_sii_image(id);
  const SiiInfo s = parse_sii(words);
  EXPECT_TRUE(s.checksum_ok);
  EXPECT_EQ(s.vendor_id, id.vendor_id);
  EXPECT_EQ(s.product_code, id.product_code);
  EXPECT_EQ(s.revision, id.revision);
  EXPECT_EQ(s.serial, id.serial);
  EXPECT_EQ(s.rx_mailbox_offset, ecatsim::kMailboxOutStart);
  EXPECT_EQ(s.tx_mailbox_size, ecatsim::kMailboxSize);
  EXPECT_NE(s.mailbox_protocols & sii::kMailboxCoe, 0);
  EXPECT_EQ(s.name, "motion-ecat-sim CiA 402 drive");
  ASSERT_EQ(s.sync_managers.size(), 4u);
  EXPECT_EQ(s.sync_managers[2].type, 3);
  EXPECT_EQ(s.sync_managers[3].start, ecatsim::kInputsStart);
  ASSERT_EQ(s.rx_pdos.size(), 1u);
  ASSERT_EQ(s.rx_pdos[0].entries.size(), 2u);
  EXPECT_EQ(s.rx_pdos[0].entries[1].index, 0x607A);
  EXPECT_EQ(s.rx_pdos[0].entries[1].bits, 32);
  EXPECT_EQ(sii_category_end(words), words.size() - 2);
  // A flipped bit in the fixed area is caught by the CRC; a truncated image never reads past its end.
  auto bad = words;
  bad[4] ^= 0x0100;
  EXPECT_FALSE(parse_sii(bad).checksum_ok);
  for (std::size_t n = 64; n < words.size(); ++n) EXPECT_NO_THROW(parse_sii({words.begin(), words.begin() + static_cast<long>(n)}));
  EXPECT_THROW(parse_sii({words.begin(), words.begin() + 10}), std::invalid_argument);
}

TEST(EthercatMailbox, HeaderRoundTripsAndRefusesOverlongLengths) {
  MailboxHeader h{100, 0x1001, 3, 2, mailbox_type::kCoe, 5};
  std::uint8_t b[6];
  encode_mailbox_header(h, b);
  MailboxHeader g;
  ASSERT_TRUE(decode_mailbox_header(b, 106, g));
  EXPECT_EQ(g.length, 100);
  EXPECT_EQ(g.address, 0x1001);
  EXPECT_EQ(g.channel, 3);
  EXPECT_EQ(g.priority, 2);
  EXPECT_EQ(g.type, mailbox_type::kCoe);
  EXPECT_EQ(g.counter, 5);
  EXPECT_FALSE(decode_mailbox_header(b, 105, g)) << "declares more than there is";
  EXPECT_FALSE(decode_mailbox_header(b, 5, g));
}

class EthercatSdo : public ::testing::Test {
 protected:
  void SetUp() override { rig.start(); }
  test::Rig rig{2};
};

TEST_F(EthercatSdo, ExpeditedTransfersBothWays) {
  EXPECT_EQ(rig.bus->sdo_read(0, 0x1000, 0) & 0xFFFF, 0x0192u) << "CiA 402 device type";
  EXPECT_EQ(rig.bus->sdo_read(1, 0x1018, 1), 0x00000C0Du);
  rig.bus->sdo_write(1, 0x6065, 0, 1234, 4);
  EXPECT_EQ(rig.bus->sdo_read(1, 0x6065, 0), 1234u);
  EXPECT_EQ(rig.bus->sdo_read(0, 0x6065, 0), 5000u) << "the other drive is untouched";
}

TEST_F(EthercatSdo, SegmentedUploadAndDownloadCarryMoreThanOneMailbox) {
  const auto version = rig.bus->sdo_upload(0, 0x100A, 0);
  EXPECT_GT(version.size(), ecatsim::kMailboxSize) << "needs segments";
  EXPECT_EQ(std::string(version.begin(), version.begin() + 15), "motion-ecat-sim");
  std::vector<std::uint8_t> blob(500);
  for (std::size_t i = 0; i < blob.size(); ++i) blob[i] = static_cast<std::uint8_t>(i * 13 + 5);
  rig.bus->sdo_download(1, 0x2010, 0, blob);
  EXPECT_EQ(rig.bus->sdo_upload(1, 0x2010, 0), blob);
  const std::vector<std::uint8_t> small = {9, 8, 7, 6, 5, 4};  // normal transfer in one message
  rig.bus->sdo_download(0, 0x2010, 0, small);
  EXPECT_EQ(rig.bus->sdo_upload(0, 0x2010, 0), small);
}

TEST_F(EthercatSdo, AbortsCarryTheirNamedCode) {
  try {
    rig.bus->sdo_read(0, 0x5555, 0);
    FAIL() << "no such object";
  } catch (const CoeSdoError& e) {
    EXPECT_EQ(e.abort_code(), canopen::sdo_abort::kNoObject);
    EXPECT_NE(std::string(e.what()).find("object does not exist"), std::string::npos) << e.what();
  }
  try {
    rig.bus->sdo_write(0, 0x1018, 1, 1, 4);
    FAIL() << "read-only";
  } catch (const CoeSdoError& e) {
    EXPECT_EQ(e.abort_code(), canopen::sdo_abort::kReadOnly);
  }
  try {
    rig.bus->sdo_write(0, 0x1600, 1, 0x60400010, 4);  // sub 0 is not 0: the mapping is in force
    FAIL() << "mapping in force";
  } catch (const CoeSdoError& e) {
    EXPECT_EQ(e.abort_code(), coe_abort::kSubIndexZeroMustBeZero);
    EXPECT_STREQ(coe_abort_text(e.abort_code()), "sub-index cannot be written, sub-index 0 must be 0 for write access");
  }
}

}  // namespace
}  // namespace motion::drivers::ethercat
