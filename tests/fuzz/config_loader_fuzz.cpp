// libFuzzer target: the YAML config loader (FAULTS.md row 14). Any input either loads or is
// rejected with ConfigException carrying located errors; nothing else may escape, crash or
// trip ASan/UBSan. A config that loads must be self-consistent: its canonical text hashes the
// same twice, and every error of a rejection names the source.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "config/hash.hpp"
#include "config/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const motion::config::Config c = motion::config::load_string(text, "fuzz.yaml");
    if (motion::config::config_hash(c) != motion::config::config_hash(c)) std::abort();
    if (c.axes.empty() || c.buses.empty() || c.groups.empty()) std::abort();  // required sections
    if (c.rt.shift_us >= c.rt.period_us) std::abort();                        // cross-checked
  } catch (const motion::config::ConfigException& e) {
    if (e.errors().empty()) std::abort();
    for (const auto& err : e.errors()) {
      if (err.file != "fuzz.yaml" || err.reason.empty()) std::abort();
    }
  }
  return 0;
}
