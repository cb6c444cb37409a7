// The fuzzer's seed corpus, replayed with any compiler: every input loads or throws
// ConfigException with well-formed errors, and nothing else escapes.

#include <filesystem>

#include "config_test_support.hpp"

namespace motion::config {
namespace {

TEST(FuzzCorpus, EverySeedLoadsOrFailsCleanly) {
  std::size_t seeds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(MOTION_FUZZ_CORPUS_DIR)) {
    if (!entry.is_regular_file()) continue;
    ++seeds;
    const std::string text = test::read_text(entry.path().string());
    try {
      (void)load_string(text, "seed");
    } catch (const ConfigException& e) {
      ASSERT_FALSE(e.errors().empty()) << entry.path();
      for (const auto& err : e.errors()) {
        EXPECT_GE(err.line, 1) << entry.path() << ": " << err.to_string();
        EXPECT_GE(err.column, 1) << entry.path() << ": " << err.to_string();
        EXPECT_FALSE(err.reason.empty()) << entry.path();
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << " escaped with " << e.what();
    }
  }
  EXPECT_GE(seeds, 5U);
}

}  // namespace
}  // namespace motion::config
