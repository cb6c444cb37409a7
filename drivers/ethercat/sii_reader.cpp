#include "drivers/ethercat/sii_reader.hpp"

#include <string>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/registers.hpp"
#include "drivers/ethercat/sii.hpp"
#include "rt/clock.hpp"

namespace motion::drivers::ethercat {
namespace {

// One read access: returns the words it delivered (2, or 4 with an 8-byte data register).
std::size_t read_at(Transport& t, std::uint16_t station, std::uint32_t word, std::uint16_t* out, rt::Nanos timeout_ns) {
  const std::string who = "SII of slave 0x" + std::to_string(station);
  std::uint8_t cmd[6];
  put_u16(cmd, sii_control::kReadCommand);
  put_u32(cmd + 2, word);
  t.write_checked(station, reg::kSiiControl, cmd, sizeof cmd, who + ": read command");
  const rt::Nanos deadline = t.clock().now() + timeout_ns;
  std::uint8_t st[2];
  for (;;) {
    t.read_checked(station, reg::kSiiControl, st, 2, who + ": status");
    const std::uint16_t s = get_u16(st);
    if ((s & (sii_control::kCommandError | sii_control::kChecksumError)) != 0) {
      throw TransportError(who + ": EEPROM error (status 0x" + std::to_string(s) + ") at word " + std::to_string(word));
    }
    if ((s & sii_control::kBusy) == 0) {
      std::uint8_t d[8] = {};
      const bool eight = (s & sii_control::kReadBytes8) != 0;
      t.read_checked(station, reg::kSiiData, d, eight ? 8 : 4, who + ": data");
      const std::size_t n = eight ? 4 : 2;
      for (std::size_t i = 0; i < n; ++i) out[i] = get_u16(d + 2 * i);
      return n;
    }
    if (t.clock().now() > deadline) throw TransportError(who + ": EEPROM busy for too long");
  }
}

}  // namespace

std::vector<std::uint16_t> read_sii(Transport& t, std::uint16_t station, rt::Nanos timeout_ns, std::size_t max_words) {
  std::vector<std::uint16_t> w;
  std::uint16_t buf[4];
  auto read_to = [&](std::size_t words) {
    while (w.size() < words && w.size() < max_words) {
      const std::size_t n = read_at(t, station, static_cast<std::uint32_t>(w.size()), buf, timeout_ns);
      w.insert(w.end(), buf, buf + n);
    }
  };
  read_to(sii::kFirstCategory);
  // Categories: a header (type, size in words) then the data; stop at the end marker.
  std::size_t at = sii::kFirstCategory;
  while (at + 2 <= max_words) {
    read_to(at + 2);
    if (w[at] == sii::kCategoryEnd || w[at] == 0xFFFF) break;
    read_to(at + 2 + w[at + 1]);
    at += 2 + w[at + 1];
  }
  if (w.size() > max_words) w.resize(max_words);
  return w;
}

}  // namespace motion::drivers::ethercat
