#include "tools/motion-ecat-sim/sii_image.hpp"

#include <string>

#include "drivers/ethercat/sii.hpp"

namespace motion::ecatsim {
namespace {

using namespace drivers::ethercat;

void put32(std::vector<std::uint16_t>& w, std::size_t at, std::uint32_t v) {
  w[at] = static_cast<std::uint16_t>(v);
  w[at + 1] = static_cast<std::uint16_t>(v >> 16);
}

void category(std::vector<std::uint16_t>& w, std::uint16_t type, std::vector<std::uint8_t> bytes) {
  if (bytes.size() % 2 != 0) bytes.push_back(0);
  w.push_back(type);
  w.push_back(static_cast<std::uint16_t>(bytes.size() / 2));
  for (std::size_t i = 0; i < bytes.size(); i += 2) w.push_back(static_cast<std::uint16_t>(bytes[i] | (bytes[i + 1] << 8)));
}

std::vector<std::uint8_t> pdo(std::uint16_t index, std::uint8_t sm, const std::vector<std::uint32_t>& entries) {
  std::vector<std::uint8_t> b = {static_cast<std::uint8_t>(index), static_cast<std::uint8_t>(index >> 8),
                                 static_cast<std::uint8_t>(entries.size()), sm, 0, 0, 0, 0};
  for (const std::uint32_t e : entries) {
    const std::uint16_t idx = static_cast<std::uint16_t>(e >> 16);
    b.insert(b.end(), {static_cast<std::uint8_t>(idx), static_cast<std::uint8_t>(idx >> 8),
                       static_cast<std::uint8_t>(e >> 8), 0, 0, static_cast<std::uint8_t>(e), 0, 0});
  }
  return b;
}

}  // namespace

std::vector<std::uint16_t> build_sii_image(const SlaveIdentity& id) {
  std::vector<std::uint16_t> w(sii::kFirstCategory, 0);
  w[0] = 0x0C08;  // PDI control: SPI-like, as the datasheets' examples; not used by the master
  w[4] = 0;       // station alias
  std::uint8_t head[14];
  for (std::size_t i = 0; i < 7; ++i) {
    head[2 * i] = static_cast<std::uint8_t>(w[i]);
    head[2 * i + 1] = static_cast<std::uint8_t>(w[i] >> 8);
  }
  w[sii::kChecksumWord] = sii_crc8(head, sizeof head);
  put32(w, sii::kVendorId, id.vendor_id);
  put32(w, sii::kProductCode, id.product_code);
  put32(w, sii::kRevision, id.revision);
  put32(w, sii::kSerial, id.serial);
  w[sii::kRxMailboxOffset] = kMailboxOutStart;
  w[sii::kRxMailboxSize] = kMailboxSize;
  w[sii::kTxMailboxOffset] = kMailboxInStart;
  w[sii::kTxMailboxSize] = kMailboxSize;
  w[sii::kMailboxProtocols] = sii::kMailboxCoe;
  w[sii::kSizeWord] = 1;  // 2 KiBit
  w[sii::kVersionWord] = 1;

  const std::string name = "motion-ecat-sim CiA 402 drive";
  std::vector<std::uint8_t> strings = {1, static_cast<std::uint8_t>(name.size())};
  strings.insert(strings.end(), name.begin(), name.end());
  category(w, sii::kCategoryStrings, strings);
  // General: group, image, order, name (string 1), reserved, CoE details (SDO, PDO assign + config).
  std::vector<std::uint8_t> general(32, 0);
  general[3] = 1;
  general[5] = 0x0D;
  category(w, sii::kCategoryGeneral, general);
  category(w, sii::kCategoryFmmu, {1, 2, 3, 0});
  std::vector<std::uint8_t> sms;
  const auto sm = [&](std::uint16_t start, std::uint16_t len, std::uint8_t control, std::uint8_t type) {
    sms.insert(sms.end(), {static_cast<std::uint8_t>(start), static_cast<std::uint8_t>(start >> 8),
                           static_cast<std::uint8_t>(len), static_cast<std::uint8_t>(len >> 8), control, 0, 1, type});
  };
  sm(kMailboxOutStart, kMailboxSize, 0x26, 1);
  sm(kMailboxInStart, kMailboxSize, 0x22, 2);
  sm(kOutputsStart, 0, 0x64, 3);
  sm(kInputsStart, 0, 0x20, 4);
  category(w, sii::kCategorySyncManager, sms);
  category(w, sii::kCategoryTxPdo, pdo(0x1A00, 3, {0x60410010, 0x60640020}));
  category(w, sii::kCategoryRxPdo, pdo(0x1600, 2, {0x60400010, 0x607A0020}));
  w.push_back(sii::kCategoryEnd);
  w.push_back(0);
  return w;
}

}  // namespace motion::ecatsim
