// libFuzzer target: the YAML config loader (docs/faults.md row 14). Any input either loads or is
// rejected with ConfigException carrying located errors; nothing else may escape, crash or
// trip ASan/UBSan. A config that loads is deterministic (the same text loads to the same
// canonical hash) and as validated as the schema says.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "config/hash.hpp"
#include "config/loader.hpp"

namespace {

constexpr const char* kName = "fuzz.yaml";

std::size_t gain_sets(const motion::config::GroupConfig& g) {
  if (g.law == "pid") return g.pid.gains.size();
  if (g.law == "ctc") return g.ctc.gains.size();
  if (g.law == "robust_ctc") return g.robust_ctc.gains.size();
  return g.adaptive_ctc.gains.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const motion::config::Config c = motion::config::load_string(text, kName);
    if (motion::config::config_hash(motion::config::load_string(text, kName)) != motion::config::config_hash(c)) {
      std::abort();
    }
    if (c.axes.empty() || c.buses.empty() || c.groups.empty()) std::abort();  // required sections
    if (c.rt.shift_us >= c.rt.period_us) std::abort();                        // cross-checked
    for (const auto& g : c.groups) {
      if (gain_sets(g) != g.axes.size()) std::abort();  // one gain set per axis of the active law
    }
  } catch (const motion::config::ConfigException& e) {
    if (e.errors().empty()) std::abort();
    for (const auto& err : e.errors()) {
      if (err.file != kName || err.reason.empty()) std::abort();
      if (err.line < 0 || (err.line > 0 && err.column < 1)) std::abort();  // line 0: the whole file
    }
  }
  return 0;
}
