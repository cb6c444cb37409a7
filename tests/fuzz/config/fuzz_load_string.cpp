// libFuzzer target for the config loader: any input either loads or throws ConfigException
// whose every error is well formed; nothing else may escape, crash or trip the sanitizers.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "config/hash.hpp"
#include "config/loader.hpp"

namespace {

constexpr const char* kName = "fuzz.yaml";

void check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const motion::config::Config config = motion::config::load_string(text, kName);
    // A config that loads is deterministic and as validated as the schema says.
    check(motion::config::config_hash(motion::config::load_string(text, kName)) ==
          motion::config::config_hash(config));
    check(!config.axes.empty() && !config.buses.empty() && !config.groups.empty());
    check(config.rt.shift_us < config.rt.period_us);
    for (const auto& group : config.groups) check(group.pid.gains.size() == group.axes.size());
  } catch (const motion::config::ConfigException& e) {
    check(!e.errors().empty());
    for (const auto& error : e.errors()) {
      check(error.file == kName && error.line >= 1 && error.column >= 1 && !error.reason.empty());
    }
  }
  return 0;
}
