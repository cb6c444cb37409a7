#include "drivers/ethercat/sii.hpp"

#include <stdexcept>

namespace motion::drivers::ethercat {
namespace {

std::uint32_t dword(const std::vector<std::uint16_t>& w, std::size_t at) {
  return static_cast<std::uint32_t>(w[at]) | (static_cast<std::uint32_t>(w[at + 1]) << 16);
}

// Category data as bytes (little-endian words), bounded by the image.
std::vector<std::uint8_t> category_bytes(const std::vector<std::uint16_t>& w, std::size_t at, std::size_t n_words) {
  std::vector<std::uint8_t> b;
  b.reserve(2 * n_words);
  for (std::size_t i = 0; i < n_words; ++i) {
    b.push_back(static_cast<std::uint8_t>(w[at + i]));
    b.push_back(static_cast<std::uint8_t>(w[at + i] >> 8));
  }
  return b;
}

std::vector<SiiPdo> parse_pdos(const std::vector<std::uint8_t>& b) {
  std::vector<SiiPdo> out;
  std::size_t at = 0;
  while (b.size() - at >= 8) {
    SiiPdo p;
    p.index = static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
    const std::size_t n = b[at + 2];
    p.sync_manager = b[at + 3];
    at += 8;
    for (std::size_t e = 0; e < n && b.size() - at >= 8; ++e, at += 8) {
      p.entries.push_back({static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8)), b[at + 2], b[at + 5]});
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

std::uint8_t sii_crc8(const std::uint8_t* bytes, std::size_t len) noexcept {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < len; ++i) {
    crc ^= bytes[i];
    for (int bit = 0; bit < 8; ++bit) crc = static_cast<std::uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x07 : crc << 1);
  }
  return crc;
}

std::size_t sii_category_end(const std::vector<std::uint16_t>& w) noexcept {
  std::size_t at = sii::kFirstCategory;
  while (at + 2 <= w.size()) {
    if (w[at] == sii::kCategoryEnd) return at;
    const std::size_t next = at + 2 + w[at + 1];
    if (next > w.size()) return w.size();
    at = next;
  }
  return w.size();
}

SiiInfo parse_sii(const std::vector<std::uint16_t>& w) {
  if (w.size() < sii::kFirstCategory) {
    throw std::invalid_argument("SII image of " + std::to_string(w.size()) + " words: the fixed area needs 64");
  }
  SiiInfo s;
  std::uint8_t head[14];
  for (std::size_t i = 0; i < 7; ++i) {
    head[2 * i] = static_cast<std::uint8_t>(w[i]);
    head[2 * i + 1] = static_cast<std::uint8_t>(w[i] >> 8);
  }
  s.checksum_ok = (w[sii::kChecksumWord] & 0xFF) == sii_crc8(head, sizeof head);
  s.vendor_id = dword(w, sii::kVendorId);
  s.product_code = dword(w, sii::kProductCode);
  s.revision = dword(w, sii::kRevision);
  s.serial = dword(w, sii::kSerial);
  s.rx_mailbox_offset = w[sii::kRxMailboxOffset];
  s.rx_mailbox_size = w[sii::kRxMailboxSize];
  s.tx_mailbox_offset = w[sii::kTxMailboxOffset];
  s.tx_mailbox_size = w[sii::kTxMailboxSize];
  s.mailbox_protocols = w[sii::kMailboxProtocols];

  std::vector<std::string> strings;
  int name_index = 0;
  std::size_t at = sii::kFirstCategory;
  while (at + 2 <= w.size() && w[at] != sii::kCategoryEnd) {
    const std::uint16_t type = w[at] & 0x7FFF;  // bit 15 marks vendor-specific categories
    const std::size_t n = w[at + 1];
    if (at + 2 + n > w.size()) break;
    const std::vector<std::uint8_t> b = category_bytes(w, at + 2, n);
    switch (type) {
      case sii::kCategoryStrings: {
        std::size_t p = 1;
        for (std::size_t k = 0; k < (b.empty() ? 0 : b[0]) && p < b.size(); ++k) {
          const std::size_t len = b[p++];
          if (len > b.size() - p) break;
          strings.emplace_back(b.begin() + static_cast<long>(p), b.begin() + static_cast<long>(p + len));
          p += len;
        }
        break;
      }
      case sii::kCategoryGeneral:
        if (b.size() >= 4) name_index = b[3];
        break;
      case sii::kCategoryFmmu: s.fmmu_usage.assign(b.begin(), b.end()); break;
      case sii::kCategorySyncManager:
        for (std::size_t p = 0; b.size() - p >= 8; p += 8) {
          s.sync_managers.push_back({static_cast<std::uint16_t>(b[p] | (b[p + 1] << 8)),
                                     static_cast<std::uint16_t>(b[p + 2] | (b[p + 3] << 8)), b[p + 4], b[p + 6],
                                     b[p + 7]});
        }
        break;
      case sii::kCategoryTxPdo: s.tx_pdos = parse_pdos(b); break;
      case sii::kCategoryRxPdo: s.rx_pdos = parse_pdos(b); break;
      default: break;
    }
    at += 2 + n;
  }
  // String indices count from 1; 0 means "no string".
  if (name_index > 0 && static_cast<std::size_t>(name_index) <= strings.size()) s.name = strings[name_index - 1];
  return s;
}

}  // namespace motion::drivers::ethercat
