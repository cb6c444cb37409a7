// The example configs load, and minimal.yaml holds exactly the required keys: dropping any
// one of its key lines is a "missing required key" error.

#include <filesystem>

#include "config_test_support.hpp"

namespace motion::config {
namespace {

std::string examples_dir() { return MOTION_CONFIG_SOURCE_DIR "/examples"; }

TEST(Examples, EveryExampleLoads) {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(examples_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    try {
      const Config c = load_file(entry.path().string());
      EXPECT_EQ(c.source, entry.path().string());
    } catch (const ConfigException& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(count, 2U);
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

TEST(Examples, MinimalHoldsOnlyRequiredKeys) {
  const auto lines = split_lines(test::read_text(MOTION_CONFIG_SOURCE_DIR "/examples/minimal.yaml"));
  std::size_t tried = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const auto indent = line.find_first_not_of(' ');
    if (indent == std::string::npos || line[indent] == '#') continue;
    const bool item = line.compare(indent, 2, "- ") == 0;
    const std::size_t key_at = item ? indent + 2 : indent;
    const auto colon = line.find(": ", key_at);
    if (colon == std::string::npos || line[key_at] == '{') continue;  // a section or flow item
    const std::string key = line.substr(key_at, colon - key_at);

    std::vector<std::string> edited = lines;
    if (item) {
      // "- name: x" followed by "  more: y": the next key moves up to start the item.
      const auto next_indent = lines[i + 1].find_first_not_of(' ');
      edited[i] = line.substr(0, key_at) + lines[i + 1].substr(next_indent);
      edited.erase(edited.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    } else {
      edited.erase(edited.begin() + static_cast<std::ptrdiff_t>(i));
    }
    ++tried;
    const auto errors = test::errors_of(join_lines(edited));
    const bool reported = std::any_of(errors.begin(), errors.end(), [&key](const ConfigError& e) {
      return e.reason == "missing required key '" + key + "'";
    });
    EXPECT_TRUE(reported) << "dropping line " << i + 1 << " (" << line << ") gave\n"
                          << test::dump(errors);
  }
  EXPECT_GE(tried, 12U);
}

}  // namespace
}  // namespace motion::config
