// load_file and the whole-document errors: names, missing files, empty and odd documents,
// and several errors reported together in source order.

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "config_test_support.hpp"

namespace motion::config {
namespace {

using test::default_text;
using test::errors_of;
using test::expect_single_error;
using test::locate;
using test::locate_after;
using test::replace_once;

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(LoadFile, NamesTheRealPathInErrorsAndSource) {
  const std::string yaml = replace_once(default_text(), "priority: 80", "priority: high");
  const std::string path = write_temp("motion_config_bad.yaml", yaml);
  try {
    (void)load_file(path);
    FAIL() << "loaded a bad file";
  } catch (const ConfigException& e) {
    ASSERT_EQ(e.errors().size(), 1U);
    const ConfigError& err = e.errors()[0];
    EXPECT_EQ(err.file, path);
    const auto at = locate_after(yaml, "priority: ");
    EXPECT_EQ(err.to_string(), path + ":" + std::to_string(at.line) + ":" +
                                   std::to_string(at.column) +
                                   ": rt.priority: expected an integer, got a string 'high'");
    EXPECT_EQ(std::string(e.what()), err.to_string());
  }
  const std::string good = write_temp("motion_config_good.yaml", default_text());
  EXPECT_EQ(load_file(good).source, good);
}

TEST(LoadFile, AMissingFileIsOneClearError) {
  const std::string path = ::testing::TempDir() + "motion_config_does_not_exist.yaml";
  std::filesystem::remove(path);
  try {
    (void)load_file(path);
    FAIL() << "loaded a missing file";
  } catch (const ConfigException& e) {
    ASSERT_EQ(e.errors().size(), 1U);
    EXPECT_EQ(e.errors()[0].line, 0);
    EXPECT_EQ(e.errors()[0].to_string(), path + ": cannot read: " + std::strerror(ENOENT));
  }
}

TEST(LoadFile, ADirectoryIsOneClearError) {
  try {
    (void)load_file(::testing::TempDir());
    FAIL() << "loaded a directory";
  } catch (const ConfigException& e) {
    ASSERT_EQ(e.errors().size(), 1U);
    EXPECT_NE(e.errors()[0].reason.find("directory"), std::string::npos);
  }
}

TEST(Document, EmptyOrOnlyComments) {
  expect_single_error("", {1, 1}, "", "the config is empty");
  expect_single_error("# nothing here\n\n", {1, 1}, "", "the config is empty");
}

TEST(Document, TopLevelMustBeAMap) {
  const std::string yaml = "\n- a\n- b\n";
  expect_single_error(yaml, locate(yaml, "- a"), "<top level>", "expected a map, got a sequence");
}

TEST(Document, OnlyOneDocument) {
  const std::string yaml = default_text() + "---\nclock: sim\n";
  expect_single_error(yaml, locate(yaml, "---"), "", "only one YAML document");
}

TEST(Document, AStrayCommaIsASyntaxErrorNotAHang) {
  // yaml-cpp's LoadAll never returns on this input; the loader must stop and point at it.
  expect_single_error(" ,", {1, 2}, "", "YAML syntax error: unexpected ','");
}

TEST(Document, KeysMustBeNames) {
  const std::string yaml = default_text() + "[a, b]: 1\n";
  expect_single_error(yaml, locate(yaml, "[a, b]"), "", "a key must be a plain name");
}

TEST(ManyErrors, AreAllReportedInSourceOrder) {
  std::string yaml = default_text();
  yaml = replace_once(yaml, "clock: real", "clock: rael");                         // choice
  yaml = replace_once(yaml, "  period_us: 1000", "  peroid_us: 1000");             // unknown
  yaml = replace_once(yaml, "  cpu: -1", "  priority: 90\n  cpu: -1");             // duplicate
  yaml = replace_once(yaml, "status_interval_s: 2.0", "status_interval_s: .nan");  // NaN
  yaml = replace_once(yaml, "substeps: 10", "substeps: 0");                        // range
  yaml = replace_once(yaml, "kd: 7.5}", "kd: zz7}");                               // type
  yaml = replace_once(yaml, "group: arm", "group: arms");                          // cross-check
  yaml = replace_once(yaml, "  dwell_s: 0.5\n", "");
  yaml += "  dwel_s: 0.5\n";  // unknown, last

  const auto errors = errors_of(yaml);
  const std::vector<std::pair<std::string, test::Place>> expected{
      {"clock", locate_after(yaml, "clock: ")},
      {"rt.peroid_us", locate(yaml, "peroid_us")},
      {"rt.priority", locate(yaml, "priority: 90")},
      {"log.status_interval_s", locate_after(yaml, "status_interval_s: ")},
      {"buses[0].substeps", locate_after(yaml, "substeps: ")},
      {"groups[0].pid.gains[1].kd", locate(yaml, "zz7")},
      {"program.group", locate(yaml, "arms")},
      {"program.dwel_s", locate(yaml, "dwel_s")},
  };
  ASSERT_EQ(errors.size(), expected.size()) << test::dump(errors);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(errors[i].key, expected[i].first) << i;
    EXPECT_EQ(errors[i].line, expected[i].second.line) << errors[i].to_string();
    EXPECT_EQ(errors[i].column, expected[i].second.column) << errors[i].to_string();
  }
  // The exception's message carries every one of them, one per line.
  try {
    (void)load_string(yaml, "t.yaml");
  } catch (const ConfigException& e) {
    for (const auto& err : errors) {
      EXPECT_NE(std::string(e.what()).find(err.to_string() + (&err == &errors.back() ? "" : "\n")),
                std::string::npos);
    }
  }
}

}  // namespace
}  // namespace motion::config
